package org.rigidparts.core;

/**
 * Closed-form least-squares rigid fit between paired 2D points (orthogonal
 * Procrustes, restricted to proper rotations). Used by ICP (thesis 3.5.6).
 */
public final class Procrustes {
    private Procrustes() {
    }

    /**
     * The rigid transform T minimising sum |T(a_k) - b_k|^2 over the given pairs,
     * with a_k = (ax[ia[k]], ay[ia[k]]) and b_k = (bx[ib[k]], by[ib[k]]).
     * Returns the identity for fewer than one pair.
     */
    public static RigidTransform fit(PointSet a, int[] ia, PointSet b, int[] ib, int count) {
        if (count <= 0) {
            return RigidTransform.IDENTITY;
        }
        double[] ax = new double[count], ay = new double[count], bx = new double[count], by = new double[count];
        double[] w = new double[count];
        for (int k = 0; k < count; k++) {
            ax[k] = a.x(ia[k]);
            ay[k] = a.y(ia[k]);
            bx[k] = b.x(ib[k]);
            by[k] = b.y(ib[k]);
            w[k] = 1;
        }
        return fitWeighted(ax, ay, bx, by, w, count);
    }

    /**
     * Weighted fit: minimises sum w_k |T(a_k) - b_k|^2 over coordinate arrays
     * of {@code n} pairs. Returns null when the weights sum to zero.
     */
    public static RigidTransform fitWeighted(double[] ax, double[] ay, double[] bx, double[] by, double[] w, int n) {
        double sw = 0, cax = 0, cay = 0, cbx = 0, cby = 0;
        for (int k = 0; k < n; k++) {
            sw += w[k];
            cax += w[k] * ax[k];
            cay += w[k] * ay[k];
            cbx += w[k] * bx[k];
            cby += w[k] * by[k];
        }
        if (!(sw > 0)) {
            return null;
        }
        cax /= sw;
        cay /= sw;
        cbx /= sw;
        cby /= sw;
        double dot = 0, cross = 0;
        for (int k = 0; k < n; k++) {
            double ux = ax[k] - cax, uy = ay[k] - cay, vx = bx[k] - cbx, vy = by[k] - cby;
            dot += w[k] * (ux * vx + uy * vy);
            cross += w[k] * (ux * vy - uy * vx);
        }
        double angle = (dot == 0 && cross == 0) ? 0 : Math.atan2(cross, dot);
        double c = Math.cos(angle), s = Math.sin(angle);
        return new RigidTransform(angle, cbx - (c * cax - s * cay), cby - (s * cax + c * cay));
    }

    /** Fit over pairs given by two equally long index arrays. */
    public static RigidTransform fit(PointSet a, int[] ia, PointSet b, int[] ib) {
        return fit(a, ia, b, ib, Math.min(ia.length, ib.length));
    }
}
