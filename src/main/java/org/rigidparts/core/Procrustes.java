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
        // fitWeighted's sums with every weight 1, read straight from the sets: multiplying by
        // 1 and adding count ones are exact, so this is the same transform to the bit, without
        // copying the pairs into five arrays on every ICP round
        double cax = 0, cay = 0, cbx = 0, cby = 0;
        for (int k = 0; k < count; k++) {
            cax += a.x(ia[k]);
            cay += a.y(ia[k]);
            cbx += b.x(ib[k]);
            cby += b.y(ib[k]);
        }
        double sw = count;
        cax /= sw;
        cay /= sw;
        cbx /= sw;
        cby /= sw;
        double dot = 0, cross = 0;
        for (int k = 0; k < count; k++) {
            double ux = a.x(ia[k]) - cax, uy = a.y(ia[k]) - cay, vx = b.x(ib[k]) - cbx, vy = b.y(ib[k]) - cby;
            dot += ux * vx + uy * vy;
            cross += ux * vy - uy * vx;
        }
        return rotationAndShift(dot, cross, cax, cay, cbx, cby);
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
        return rotationAndShift(dot, cross, cax, cay, cbx, cby);
    }

    /** The rotation that the correlation sums give, and the shift that takes centroid a onto centroid b. */
    private static RigidTransform rotationAndShift(double dot, double cross, double cax, double cay, double cbx,
            double cby) {
        double angle = (dot == 0 && cross == 0) ? 0 : Math.atan2(cross, dot);
        double c = Math.cos(angle), s = Math.sin(angle);
        return new RigidTransform(angle, cbx - (c * cax - s * cay), cby - (s * cax + c * cay));
    }

    /** Fit over pairs given by two equally long index arrays. */
    public static RigidTransform fit(PointSet a, int[] ia, PointSet b, int[] ib) {
        return fit(a, ia, b, ib, Math.min(ia.length, ib.length));
    }
}
