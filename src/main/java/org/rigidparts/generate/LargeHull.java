package org.rigidparts.generate;

import java.util.Arrays;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

/**
 * Dense hulls of any size without a raster, for scaling benchmarks: the
 * hull pixels of a model drawn so large that its image would not fit in
 * memory (200,000 hull pixels is a canvas of some 40,000 px square). Each
 * shape's outline is walked in steps of under a pixel, a point is kept when
 * no other shape of the pose covers it, and the points are rounded to pixels
 * without duplicates, so the result samples the silhouette's outline every
 * pixel as the dense test data does.
 */
public final class LargeHull {
    /** Outline points of one pose, on the pixel grid, and the 1-based part of each. */
    public static final class Pose2D {
        public final PointSet points;
        public final int[] labels;
        /** Each part's frame, {cos, sin, x, y, angle}: a child's origin is its joint. */
        final double[][] frames;

        Pose2D(PointSet points, int[] labels, double[][] frames) {
            this.points = points;
            this.labels = labels;
            this.frames = frames;
        }

        /** Where the joint of 0-based {@code part} to its parent lies, {x, y}. */
        public double[] joint(int part) {
            return new double[] {frames[part][2], frames[part][3]};
        }

        /** The true motion of 0-based {@code part} from this pose to {@code other}. */
        public RigidTransform motionTo(Pose2D other, int part) {
            double[] a = frames[part], b = other.frames[part];
            double angle = b[4] - a[4], c = Math.cos(angle), sn = Math.sin(angle);
            return new RigidTransform(angle, b[2] - (c * a[2] - sn * a[3]), b[3] - (sn * a[2] + c * a[3]));
        }
    }

    private LargeHull() {
    }

    /** The outline of {@code model} in {@code pose}, scaled by {@code scale}. */
    public static Pose2D draw(ArticulatedModel model, Pose pose, double scale) {
        ArticulatedModel m = model.scaled(scale);
        double[][] f = new Pose(pose.rootX * scale, pose.rootY * scale, pose.rootDegrees, pose.jointDegrees)
                .partFrames(m);
        // every shape in world terms: centre, semi-axes, angle, owner
        int count = 0;
        for (int i = 0; i < m.partCount(); i++) {
            ArticulatedModel.PartSpec p = m.parts().get(i);
            count += p.shapes.size() + (p.parent >= 0 && p.discRadius > 0 ? 1 : 0);
        }
        double[][] shape = new double[count][];
        int k = 0;
        for (int i = 0; i < m.partCount(); i++) {
            ArticulatedModel.PartSpec p = m.parts().get(i);
            if (p.parent >= 0 && p.discRadius > 0) {
                shape[k++] = world(f[i], Ellipse.circle(0, 0, p.discRadius), i + 1, 0);
            }
            for (PartShape e : p.shapes) {
                if (!(e instanceof Ellipse)) {
                    throw new IllegalArgumentException("large hulls are drawn of ellipses only: " + model.name());
                }
                shape[k++] = world(f[i], (Ellipse) e, i + 1, 1);
            }
        }
        long[] keys = new long[1 << 12];
        int n = 0;
        for (double[] s : shape) {
            double a = s[2], b = s[3];
            // Ramanujan's perimeter, walked in steps of at most half a pixel
            double perimeter = Math.PI * (3 * (a + b) - Math.sqrt((3 * a + b) * (a + 3 * b)));
            int steps = (int) Math.ceil(2 * perimeter) + 8;
            double c = s[7], sn = s[8];
            for (int t = 0; t < steps; t++) {
                double u = 2 * Math.PI * t / steps;
                double ex = a * StrictMath.cos(u), ey = b * StrictMath.sin(u);
                double x = s[0] + c * ex - sn * ey, y = s[1] + sn * ex + c * ey;
                if (covered(shape, s, x, y)) {
                    continue;
                }
                if (n == keys.length) {
                    keys = Arrays.copyOf(keys, 2 * n);
                }
                keys[n++] = key(Math.round(x), Math.round(y), owner(shape, x, y));
            }
        }
        Arrays.sort(keys, 0, n);
        double[] px = new double[n], py = new double[n];
        int[] labels = new int[n];
        int kept = 0;
        long last = Long.MIN_VALUE;
        for (int j = 0; j < n; j++) {
            long pixel = keys[j] >>> 8;
            if (j > 0 && pixel == last) {
                continue; // one point per pixel; the lowest label wins, as sorting put it first
            }
            last = pixel;
            px[kept] = (pixel >>> 27) - OFFSET;
            py[kept] = (pixel & ((1L << 27) - 1)) - OFFSET;
            labels[kept++] = (int) (keys[j] & 0xff);
        }
        return new Pose2D(new PointSet(Arrays.copyOf(px, kept), Arrays.copyOf(py, kept)), Arrays.copyOf(labels, kept),
                f);
    }

    /**
     * A puppet pair drawn so large that each pose has about {@code points}
     * hull pixels: the two poses of the committed puppet-arms case.
     */
    public static Pose2D[] puppetPair(int points) {
        ArticulatedModel puppet = Models.puppet();
        Pose stand = Catalog.puppet(0, 0, 0, 0, 5, 10, 5, 10, 3, -3, 3, -3);
        Pose arms = Catalog.puppet(0, 0, 0, -12, 75, 50, 80, 45, 15, -15, 15, -15);
        int atOne = draw(puppet, stand, 1.0).points.size();
        double scale = points / (double) atOne;
        return new Pose2D[] {draw(puppet, stand, scale), draw(puppet, arms, scale)};
    }

    private static final long OFFSET = 1L << 25;

    private static long key(long x, long y, int label) {
        return (((x + OFFSET) << 27 | (y + OFFSET)) << 8) | label;
    }

    private static double[] world(double[] frame, Ellipse e, int owner, int isShape) {
        double c = frame[0], s = frame[1];
        double angle = frame[4] + e.tilt;
        return new double[] {c * e.cx - s * e.cy + frame[2], s * e.cx + c * e.cy + frame[3], e.a, e.b,
            angle, owner, isShape, StrictMath.cos(angle), StrictMath.sin(angle)};
    }

    /** Strictly inside another shape, by more than a hair: then the point is no hull point. */
    private static boolean covered(double[][] shapes, double[] self, double x, double y) {
        for (double[] s : shapes) {
            if (s != self && inside(s, x, y, 1 - 1e-9)) {
                return true;
            }
        }
        return false;
    }

    /** The part that owns (x, y) as HullRenderer paints it: a part's own shapes win over joint discs. */
    private static int owner(double[][] shapes, double x, double y) {
        int disc = 0;
        for (double[] s : shapes) {
            if (inside(s, x, y, 1 + 1e-9)) {
                if (s[6] == 1) {
                    return (int) s[5];
                }
                disc = (int) s[5];
            }
        }
        return disc;
    }

    private static boolean inside(double[] s, double x, double y, double limit) {
        double dx = x - s[0], dy = y - s[1];
        double c = s[7], sn = s[8];
        double u = (c * dx + sn * dy) / s[2], v = (-sn * dx + c * dy) / s[3];
        return u * u + v * v < limit;
    }
}
