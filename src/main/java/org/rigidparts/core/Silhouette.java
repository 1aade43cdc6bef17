package org.rigidparts.core;

/**
 * The region a closed hull encloses, on a grid: every hull point is drawn as
 * a disc wide enough to close the gaps between samples, and what the
 * background reached from the grid's border does not cover is inside. A hull
 * with a gap wider than the discs leaks, and then nothing is inside.
 */
public final class Silhouette {
    /** Most grid cells; a coarser grid is used beyond. */
    static final int MAX_CELLS = 1 << 24;

    private final double radius;
    private final double x0;
    private final double y0;
    private final double cell;
    private final int nx;
    private final int ny;
    /** 0 background reached from the border, 1 the hull's discs, 2 enclosed. */
    private final byte[] kind;

    /** @param radius disc radius of each hull point, px: at least half the widest gap to close */
    public Silhouette(PointSet hull, double radius) {
        this.radius = radius;
        double minX = Double.POSITIVE_INFINITY, minY = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY, maxY = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < hull.size(); i++) {
            minX = Math.min(minX, hull.x(i));
            minY = Math.min(minY, hull.y(i));
            maxX = Math.max(maxX, hull.x(i));
            maxY = Math.max(maxY, hull.y(i));
        }
        double c = Math.max(0.5, radius / 2);
        if (hull.size() == 0) {
            minX = minY = maxX = maxY = 0;
        }
        double margin = radius + 2 * c;
        while (cells(maxX - minX + 2 * margin, c) * (double) cells(maxY - minY + 2 * margin, c) > MAX_CELLS) {
            c *= 2;
            margin = radius + 2 * c;
        }
        cell = c;
        x0 = minX - margin;
        y0 = minY - margin;
        nx = cells(maxX - minX + 2 * margin, c);
        ny = cells(maxY - minY + 2 * margin, c);
        kind = new byte[nx * ny];
        int reach = (int) Math.ceil(radius / c);
        for (int i = 0; i < hull.size(); i++) {
            double px = hull.x(i), py = hull.y(i);
            int cx = (int) ((px - x0) / c), cy = (int) ((py - y0) / c);
            for (int gy = Math.max(0, cy - reach); gy <= Math.min(ny - 1, cy + reach); gy++) {
                for (int gx = Math.max(0, cx - reach); gx <= Math.min(nx - 1, cx + reach); gx++) {
                    double dx = x0 + (gx + 0.5) * c - px, dy = y0 + (gy + 0.5) * c - py;
                    if (dx * dx + dy * dy <= radius * radius) {
                        kind[gy * nx + gx] = 1;
                    }
                }
            }
        }
        fillFromBorder();
    }

    public double radius() {
        return radius;
    }

    private static int cells(double extent, double c) {
        return Math.max(1, (int) Math.ceil(extent / c) + 1);
    }

    /** Marks every background cell not reached from the border as enclosed. */
    private void fillFromBorder() {
        int n = nx * ny;
        boolean[] reached = new boolean[n];
        int[] queue = new int[n];
        int head = 0, tail = 0;
        for (int gx = 0; gx < nx; gx++) {
            tail = seed(gx, reached, queue, tail);
            tail = seed((ny - 1) * nx + gx, reached, queue, tail);
        }
        for (int gy = 0; gy < ny; gy++) {
            tail = seed(gy * nx, reached, queue, tail);
            tail = seed(gy * nx + nx - 1, reached, queue, tail);
        }
        while (head < tail) {
            int q = queue[head++], gx = q % nx, gy = q / nx;
            if (gx > 0) {
                tail = seed(q - 1, reached, queue, tail);
            }
            if (gx < nx - 1) {
                tail = seed(q + 1, reached, queue, tail);
            }
            if (gy > 0) {
                tail = seed(q - nx, reached, queue, tail);
            }
            if (gy < ny - 1) {
                tail = seed(q + nx, reached, queue, tail);
            }
        }
        for (int q = 0; q < n; q++) {
            if (kind[q] == 0 && !reached[q]) {
                kind[q] = 2;
            }
        }
    }

    private int seed(int q, boolean[] reached, int[] queue, int tail) {
        if (kind[q] == 0 && !reached[q]) {
            reached[q] = true;
            queue[tail++] = q;
        }
        return tail;
    }

    /** Whether (x, y) lies inside the hull, off the hull's own discs. */
    public boolean encloses(double x, double y) {
        int gx = (int) Math.floor((x - x0) / cell), gy = (int) Math.floor((y - y0) / cell);
        return gx >= 0 && gy >= 0 && gx < nx && gy < ny && kind[gy * nx + gx] == 2;
    }

    /**
     * How far a ray from (x, y) along the unit direction (dx, dy) runs before
     * it reaches the background outside the hull: through the hull's discs
     * and what they enclose. NaN when it has not reached it after
     * {@code maxLength}.
     */
    public double toBackground(double x, double y, double dx, double dy, double maxLength) {
        double step = cell / 2;
        for (double t = step; t <= maxLength; t += step) {
            int gx = (int) Math.floor((x + t * dx - x0) / cell), gy = (int) Math.floor((y + t * dy - y0) / cell);
            if (gx < 0 || gy < 0 || gx >= nx || gy >= ny || kind[gy * nx + gx] == 0) {
                return t;
            }
        }
        return Double.NaN;
    }
}
