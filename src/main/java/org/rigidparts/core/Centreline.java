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
    /**
     * Share of points in a full 2 x 2 block, at least, of a pen's band: the
     * pens of the tune split measure 1.0, filled silhouettes with outlines a pixel
     * wide 0.5 to 0.85 (their limbs under 11 px stay filled strokes), and
     * they are left as they are.
     */
    static final double BAND = 0.9;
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
        return shares(p, spacing)[0];
    }

    /**
     * The width ({@link #width}) and the share of points that are a corner
     * of some full 2 x 2 block: on a pen's band every point is, on a filled
     * silhouette's outline one pixel wide none is, so a hull whose thin
     * limbs were kept as filled strokes but whose other parts are outlines
     * is not a pen's band.
     */
    static double[] shares(PointSet p, double spacing) {
        int n = p.size();
        if (n == 0 || !(spacing > 0)) {
            return new double[] {0, 0};
        }
        long[] sorted = new long[n];
        for (int i = 0; i < n; i++) {
            sorted[i] = cell(Math.round(p.x(i) / spacing), Math.round(p.y(i) / spacing));
        }
        java.util.Arrays.sort(sorted);
        int full = 0, corner = 0;
        for (int i = 0; i < n; i++) {
            long cx = Math.round(p.x(i) / spacing), cy = Math.round(p.y(i) / spacing);
            boolean first = false, any = false;
            for (int dy = -1; dy <= 0; dy++) {
                for (int dx = -1; dx <= 0; dx++) {
                    boolean block = true;
                    for (int k = 0; k < 4 && block; k++) {
                        block = java.util.Arrays.binarySearch(sorted, cell(cx + dx + k % 2, cy + dy + k / 2)) >= 0;
                    }
                    first |= block && dx == 0 && dy == 0;
                    any |= block;
                }
            }
            full += first ? 1 : 0;
            corner += any ? 1 : 0;
        }
        double f = Math.min(0.9, full / (double) n);
        return new double[] {1 / (1 - f), corner / (double) n};
    }

    private static long cell(long cx, long cy) {
        return (cx << 32) ^ (cy & 0xffffffffL);
    }

    /**
     * The points moved onto the middle of their band, in the same order, or
     * {@code p} itself when the band is thin ({@link #width} at most
     * {@link #THIN}) or is no band ({@link #BAND}).
     */
    public static PointSet of(PointSet p, double spacing) {
        double[] shares = shares(p, spacing);
        double w = shares[0];
        if (w <= THIN || shares[1] < BAND) {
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
