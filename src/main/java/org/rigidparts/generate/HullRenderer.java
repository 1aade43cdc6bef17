package org.rigidparts.generate;

import java.util.Random;
import org.rigidparts.core.HullPixels;
import org.rigidparts.core.IntList;

/**
 * Draws a posed model as a filled silhouette (each part's shapes, see
 * PartShape), then samples its hull: every
 * boundary pixel (dense) or points at random steps (7-10 px traced, 3-6 px sparse) along the
 * marching-squares contour (traced). Uses StrictMath so the same seed draws
 * the same pixels on every JVM.
 */
public final class HullRenderer {
    private final int width;
    private final int height;

    public HullRenderer(int width, int height) {
        this.width = width;
        this.height = height;
    }

    /**
     * Owner of every pixel: 0 outside, else the 1-based part. A joint disc
     * belongs to its child part; the bones are painted after the discs, so
     * the part shapes themselves win where they overlap a disc.
     */
    int[] paint(ArticulatedModel model, Pose pose) {
        int[] owner = new int[width * height];
        double[][] f = pose.partFrames(model);
        for (int i = 0; i < model.partCount(); i++) {
            ArticulatedModel.PartSpec p = model.parts().get(i);
            if (p.parent >= 0 && p.discRadius > 0) {
                Ellipse.circle(0, 0, p.discRadius).paint(owner, width, height, i + 1, f[i]);
            }
        }
        for (int i = 0; i < model.partCount(); i++) {
            for (PartShape e : model.parts().get(i).shapes) {
                e.paint(owner, width, height, i + 1, f[i]);
            }
        }
        return owner;
    }

    /** World positions of the joints as {x, y, discRadius, childPart}. */
    static double[][] joints(ArticulatedModel model, Pose pose) {
        double[][] f = pose.partFrames(model);
        IntList children = new IntList();
        for (int i = 0; i < model.partCount(); i++) {
            if (model.parts().get(i).parent >= 0) {
                children.add(i);
            }
        }
        double[][] j = new double[children.size()][];
        for (int k = 0; k < children.size(); k++) {
            int i = children.get(k);
            j[k] = new double[] {f[i][2], f[i][3], model.parts().get(i).discRadius, i + 1};
        }
        return j;
    }

    /**
     * Renders the pose's hull points, then adds {@code specks} noise points far
     * from the object. A filled pose is drawn as its dense twin is, the same
     * random numbers and all, and then gets its holes; its image is the whole
     * silhouette with the specks, and its points are what
     * {@link HullPixels} reads back from that image.
     */
    public RenderedPose render(ArticulatedModel model, Pose pose, Sampling sampling, int specks, Random rng) {
        int[] owner = paint(model, pose);
        IntList px = new IntList(), py = new IntList();
        if (sampling == Sampling.DENSE || sampling == Sampling.FILLED) {
            boundaryPixels(owner, px, py);
        } else {
            tracedContour(owner, rng, px, py, sampling.minStep, sampling.maxStep);
        }
        IntList labels = new IntList(px.size());
        for (int i = 0; i < px.size(); i++) {
            labels.add(owner[py.get(i) * width + px.get(i)]);
        }
        addSpecks(owner, specks, sampling, rng, px, py, labels);
        if (sampling == Sampling.FILLED) {
            return filled(model, pose, owner, px, py, labels);
        }
        return new RenderedPose(width, height, px.toArray(), py.toArray(), labels.toArray(), joints(model, pose),
                null);
    }

    /** The filled pose: the silhouette with its holes, and the specks (label 0 in the lists), as its image. */
    private RenderedPose filled(ArticulatedModel model, Pose pose, int[] owner, IntList px, IntList py,
            IntList labels) {
        Holes.punch(owner, width, height, Holes.of(model), pose.partFrames(model));
        boolean[] image = new boolean[owner.length];
        for (int i = 0; i < owner.length; i++) {
            image[i] = owner[i] != 0;
        }
        for (int i = 0; i < px.size(); i++) {
            if (labels.get(i) == 0) {
                image[py.get(i) * width + px.get(i)] = true;
            }
        }
        HullPixels hull = HullPixels.of(image, width, height);
        IntList hx = new IntList(), hy = new IntList(), truth = new IntList();
        for (int i = 0; i < image.length; i++) {
            if (hull.isHull(i)) {
                hx.add(i % width);
                hy.add(i / width);
                truth.add(owner[i]);
            }
        }
        return new RenderedPose(width, height, hx.toArray(), hy.toArray(), truth.toArray(), joints(model, pose),
                image);
    }

    private boolean inside(int[] owner, int x, int y) {
        return x >= 0 && y >= 0 && x < width && y < height && owner[y * width + x] != 0;
    }

    private void boundaryPixels(int[] owner, IntList px, IntList py) {
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                if (inside(owner, x, y) && (!inside(owner, x - 1, y) || !inside(owner, x + 1, y)
                        || !inside(owner, x, y - 1) || !inside(owner, x, y + 1))) {
                    px.add(x);
                    py.add(y);
                }
            }
        }
    }

    /**
     * Walks every closed contour of the silhouette (marching squares, with
     * diagonal foreground pixels taken as connected) and drops a point at
     * random steps of arc length between the two given. Each point is the foreground pixel
     * next to its contour position.
     */
    private void tracedContour(int[] owner, Random rng, IntList px, IntList py, double minStep, double maxStep) {
        // Edge points sit on the links between neighbouring pixel centres; the grid is padded by
        // one pixel on each side so that every contour closes.
        int gw = width + 2, gh = height + 2;
        int edges = gw * gh * 2;
        int[] nb1 = new int[edges], nb2 = new int[edges];
        java.util.Arrays.fill(nb1, -1);
        java.util.Arrays.fill(nb2, -1);
        for (int y = -1; y < height; y++) {
            for (int x = -1; x < width; x++) {
                boolean tl = inside(owner, x, y), tr = inside(owner, x + 1, y);
                boolean bl = inside(owner, x, y + 1), br = inside(owner, x + 1, y + 1);
                int top = hEdge(x, y, gw), bottom = hEdge(x, y + 1, gw);
                int left = vEdge(x, y, gw), right = vEdge(x + 1, y, gw);
                if (tl && br && !tr && !bl) {
                    link(nb1, nb2, top, right);
                    link(nb1, nb2, left, bottom);
                } else if (tr && bl && !tl && !br) {
                    link(nb1, nb2, top, left);
                    link(nb1, nb2, right, bottom);
                } else {
                    int[] crossing = new int[4];
                    int n = 0;
                    if (tl != tr) {
                        crossing[n++] = top;
                    }
                    if (bl != br) {
                        crossing[n++] = bottom;
                    }
                    if (tl != bl) {
                        crossing[n++] = left;
                    }
                    if (tr != br) {
                        crossing[n++] = right;
                    }
                    if (n == 2) {
                        link(nb1, nb2, crossing[0], crossing[1]);
                    }
                }
            }
        }
        boolean[] visited = new boolean[edges];
        boolean[] taken = new boolean[width * height];
        for (int start = 0; start < edges; start++) {
            if (nb1[start] < 0 || visited[start]) {
                continue;
            }
            IntList loop = new IntList();
            int prev = -1, cur = start;
            while (!visited[cur]) {
                visited[cur] = true;
                loop.add(cur);
                int next = nb1[cur] != prev ? nb1[cur] : nb2[cur];
                if (next < 0) {
                    break;
                }
                prev = cur;
                cur = next;
            }
            sampleLoop(owner, loop, gw, rng, taken, px, py, minStep, maxStep);
        }
    }

    private void sampleLoop(int[] owner, IntList loop, int gw, Random rng, boolean[] taken, IntList px,
            IntList py, double minStep, double maxStep) {
        int n = loop.size();
        double[] ex = new double[n + 1], ey = new double[n + 1];
        for (int k = 0; k <= n; k++) {
            int e = loop.get(k % n);
            ex[k] = edgeX(e, gw);
            ey[k] = edgeY(e, gw);
        }
        double total = 0;
        double[] cum = new double[n + 1];
        for (int k = 1; k <= n; k++) {
            total += Math.hypot(ex[k] - ex[k - 1], ey[k] - ey[k - 1]);
            cum[k] = total;
        }
        double step = maxStep - minStep;
        double pos = rng.nextDouble() * minStep;
        int seg = 1;
        int placed = 0;
        // Stop short of the start so that the closing gap is no smaller than a step.
        while (pos < total - minStep + 1e-9 || (pos < total && placed == 0)) {
            while (cum[seg] < pos) {
                seg++;
            }
            double t = (pos - cum[seg - 1]) / Math.max(1e-12, cum[seg] - cum[seg - 1]);
            int e = loop.get((t < 0.5 ? seg - 1 : seg) % n);
            int[] pix = insidePixel(owner, e, gw);
            int key = pix[1] * width + pix[0];
            if (!taken[key]) {
                taken[key] = true;
                px.add(pix[0]);
                py.add(pix[1]);
            }
            placed++;
            pos += minStep + rng.nextDouble() * step;
        }
    }

    private int[] insidePixel(int[] owner, int e, int gw) {
        int cell = e >> 1;
        int x = cell % gw - 1, y = cell / gw - 1;
        if ((e & 1) == 0) { // horizontal link (x, y) - (x + 1, y)
            return inside(owner, x, y) ? new int[] {x, y} : new int[] {x + 1, y};
        }
        return inside(owner, x, y) ? new int[] {x, y} : new int[] {x, y + 1};
    }

    private static int hEdge(int x, int y, int gw) {
        return ((y + 1) * gw + (x + 1)) * 2;
    }

    private static int vEdge(int x, int y, int gw) {
        return ((y + 1) * gw + (x + 1)) * 2 + 1;
    }

    private static double edgeX(int e, int gw) {
        int cell = e >> 1;
        return (cell % gw - 1) + ((e & 1) == 0 ? 0.5 : 0.0);
    }

    private static double edgeY(int e, int gw) {
        int cell = e >> 1;
        return (cell / gw - 1) + ((e & 1) == 0 ? 0.0 : 0.5);
    }

    private static void link(int[] nb1, int[] nb2, int a, int b) {
        attach(nb1, nb2, a, b);
        attach(nb1, nb2, b, a);
    }

    private static void attach(int[] nb1, int[] nb2, int a, int b) {
        if (nb1[a] < 0) {
            nb1[a] = b;
        } else {
            nb2[a] = b;
        }
    }

    /**
     * Noise: isolated specks at least 40 px from the object, one pixel for
     * traced data and a 2x2 block for dense data.
     */
    private void addSpecks(int[] owner, int specks, Sampling sampling, Random rng, IntList px, IntList py,
            IntList labels) {
        int placed = 0, tries = 0;
        int size = sampling == Sampling.DENSE || sampling == Sampling.FILLED ? 2 : 1;
        while (placed < specks && tries < 10000) {
            tries++;
            int x = 2 + rng.nextInt(width - 4), y = 2 + rng.nextInt(height - 4);
            if (nearObject(owner, x, y, 40) || nearPoints(px, py, x, y, 20)) {
                continue;
            }
            for (int dy = 0; dy < size; dy++) {
                for (int dx = 0; dx < size; dx++) {
                    px.add(x + dx);
                    py.add(y + dy);
                    labels.add(0);
                }
            }
            placed++;
        }
    }

    private boolean nearObject(int[] owner, int x, int y, int r) {
        for (int yy = Math.max(0, y - r); yy <= Math.min(height - 1, y + r); yy++) {
            for (int xx = Math.max(0, x - r); xx <= Math.min(width - 1, x + r); xx++) {
                if (owner[yy * width + xx] != 0) {
                    return true;
                }
            }
        }
        return false;
    }

    private static boolean nearPoints(IntList px, IntList py, int x, int y, int r) {
        for (int i = 0; i < px.size(); i++) {
            if (Math.abs(px.get(i) - x) <= r && Math.abs(py.get(i) - y) <= r) {
                return true;
            }
        }
        return false;
    }
}
