package org.rigidparts.core;

/**
 * The centre lines of hulls drawn with a thick pen. A band w spacings wide
 * holds about w points per spacing of its length; a motion that lays a
 * point anywhere on the band then looks exact, and thinning such a band
 * picks points from both of its edges. So a thick band's points are moved
 * onto its middle by mean shift (each one, a few times, to the centroid of
 * the band's points within one width of it), which for a straight band of
 * uniform density converges on the midline and leaves thin lines alone.
 */
public final class Centreline {
    /** Bands at most this many spacings wide count as thin: a band of two pixels measures about 2. */
    static final double THIN = 1.5;
    /** Mean-shift steps: each takes a point more than half way to the midline. */
    static final int STEPS = 5;

    private Centreline() {
    }

    /**
     * The band's width in spacings, from how many points have their
     * neighbours one spacing right, below, and right below all on the hull
     * (rounded to a grid of the spacing): on a band w wide a share
     * f = (w - 1) / w of them, on a line one pixel wide almost none, since
     * an 8-connected line holds a full 2 x 2 block only where it touches
     * itself. So w = 1 / (1 - f). The raster edges of a curved band hold
     * fewer full blocks, so wide pens measure a little low (a ring drawn
     * 5 px wide measures 3.9); the mean shift still converges, only in more
     * steps.
     */
    public static double width(PointSet p, double spacing) {
        int n = p.size();
        if (n == 0 || !(spacing > 0)) {
            return 0;
        }
        long[] cells = new long[n];
        for (int i = 0; i < n; i++) {
            cells[i] = cell(Math.round(p.x(i) / spacing), Math.round(p.y(i) / spacing));
        }
        long[] sorted = cells.clone();
        java.util.Arrays.sort(sorted);
        int full = 0;
        for (int i = 0; i < n; i++) {
            long cx = Math.round(p.x(i) / spacing), cy = Math.round(p.y(i) / spacing);
            if (java.util.Arrays.binarySearch(sorted, cell(cx + 1, cy)) >= 0
                    && java.util.Arrays.binarySearch(sorted, cell(cx, cy + 1)) >= 0
                    && java.util.Arrays.binarySearch(sorted, cell(cx + 1, cy + 1)) >= 0) {
                full++;
            }
        }
        double f = Math.min(0.9, full / (double) n);
        return 1 / (1 - f);
    }

    private static long cell(long cx, long cy) {
        return (cx << 32) ^ (cy & 0xffffffffL);
    }

    /**
     * The points moved onto the middle of their band, in the same order, or
     * {@code p} itself when the band is thin ({@link #width} at most
     * {@link #THIN}).
     */
    public static PointSet of(PointSet p, double spacing) {
        double w = width(p, spacing);
        if (w <= THIN) {
            return p;
        }
        int n = p.size();
        double radius = w * spacing;
        GridIndex index = new GridIndex(p, radius);
        double[] x = p.xs(), y = p.ys();
        double[] sum = new double[3];
        for (int s = 0; s < STEPS; s++) {
            for (int i = 0; i < n; i++) {
                sum[0] = 0;
                sum[1] = 0;
                sum[2] = 0;
                index.forEachWithin(x[i], y[i], radius, j -> {
                    sum[0] += p.x(j);
                    sum[1] += p.y(j);
                    sum[2]++;
                });
                if (sum[2] > 0) {
                    x[i] = sum[0] / sum[2];
                    y[i] = sum[1] / sum[2];
                }
            }
        }
        return PointSet.wrap(x, y);
    }
}
