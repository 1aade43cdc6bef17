package org.rigidparts.core;

/**
 * For each hull point, the hull point facing it across the object's inside:
 * the other side of a limb, say. Both sides of a thin limb move together,
 * but they lie farther apart than the hull neighbourhood reaches, so a
 * smoothing term over hull neighbours alone lets the two sides take
 * different parts. The opposite point links them.
 *
 * <p>A point's two normals are followed across the silhouette (the hull's
 * discs and what they enclose) to the background: the one that crosses the
 * inside runs longer, and the hull point nearest to where it comes out is
 * the opposite one. The discs merge across a thin limb, so this works where
 * the inside is narrower than they are.
 */
public final class OppositePoints {
    /** Neighbours the tangent of a point is fitted to. */
    static final int TANGENT_NEIGHBOURS = 12;

    /** Least |cosine| between the normals of two opposite points. */
    static final double PARALLEL = Math.cos(Math.toRadians(30));

    private OppositePoints() {
    }

    /**
     * @param hull the hull points
     * @param silhouette the region the hull encloses
     * @param tangentRadius neighbourhood of the tangent fit, px
     * @param maxLength longest chord across the inside that links two points, px
     * @return for each point the index of its opposite point, or -1
     */
    public static int[] find(PointSet hull, Silhouette silhouette, double tangentRadius, double maxLength) {
        int n = hull.size();
        int[] opposite = new int[n];
        java.util.Arrays.fill(opposite, -1);
        Neighbourhoods nb = Neighbourhoods.build(hull, TANGENT_NEIGHBOURS, tangentRadius);
        GridIndex index = new GridIndex(hull, Math.max(1.0, silhouette.radius()));
        double band = silhouette.radius();
        double[] normal = new double[n];
        for (int i = 0; i < n; i++) {
            if (nb.count(i) < 2) {
                normal[i] = Double.NaN;
                continue;
            }
            double mx = hull.x(i), my = hull.y(i);
            for (int m = 0; m < nb.count(i); m++) {
                mx += hull.x(nb.neighbour(i, m));
                my += hull.y(nb.neighbour(i, m));
            }
            int k = nb.count(i) + 1;
            mx /= k;
            my /= k;
            double sxx = 0, sxy = 0, syy = 0;
            for (int m = -1; m < nb.count(i); m++) {
                int j = m < 0 ? i : nb.neighbour(i, m);
                double dx = hull.x(j) - mx, dy = hull.y(j) - my;
                sxx += dx * dx;
                sxy += dx * dy;
                syy += dy * dy;
            }
            // direction of least spread: the normal
            normal[i] = 0.5 * Math.atan2(2 * sxy, sxx - syy) + Math.PI / 2;
        }
        for (int i = 0; i < n; i++) {
            if (Double.isNaN(normal[i])) {
                continue;
            }
            double angle = normal[i];
            double nx = Math.cos(angle), ny = Math.sin(angle);
            double x = hull.x(i), y = hull.y(i);
            // Outwards the ray leaves the hull's discs after one radius; inwards it crosses the
            // inside first. The far side's hull lies one radius before the ray comes out.
            double out = Double.NEGATIVE_INFINITY;
            int bestJ = -1;
            for (int sign = -1; sign <= 1; sign += 2) {
                double t = silhouette.toBackground(x, y, sign * nx, sign * ny, maxLength + band);
                if (Double.isNaN(t) || t < 2 * band || t <= out) {
                    continue;
                }
                double ex = x + sign * nx * (t - band), ey = y + sign * ny * (t - band);
                int j = index.nearestWithin(ex, ey, band);
                // the two sides of a limb run alike; a crossing edge of another part does not
                if (j >= 0 && j != i && !Double.isNaN(normal[j])
                        && Math.abs(Math.cos(normal[j] - angle)) >= PARALLEL) {
                    out = t;
                    bestJ = j;
                }
            }
            opposite[i] = bestJ;
        }
        return opposite;
    }
}
