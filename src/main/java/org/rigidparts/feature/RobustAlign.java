package org.rigidparts.feature;

import org.rigidparts.core.Procrustes;
import org.rigidparts.core.RigidTransform;

/**
 * Weighted, truncated ICP: each point pairs with its closest point in the
 * other pose only while they lie within a cut-off distance, and counts with
 * a fixed weight (the joint weights of {@link LinkedPartSearch}); the
 * cut-off shrinks from three times the overlap distance to the overlap
 * distance. Points of a neighbouring part, which cannot align, drop out
 * instead of pulling the fit away.
 */
final class RobustAlign {
    private RobustAlign() {
    }

    static RigidTransform refine(Subset src, Subset dst, RigidTransform t, double[] w, double tau) {
        int n = src.size();
        double[] ax = new double[n], ay = new double[n], bx = new double[n], by = new double[n], ww = new double[n];
        for (double cut : new double[] {3 * tau, 2 * tau, 1.5 * tau, tau}) {
            for (int it = 0; it < 10; it++) {
                int m = 0;
                for (int i = 0; i < n; i++) {
                    if (w[i] == 0) {
                        continue;
                    }
                    double x = t.applyX(src.points.x(i), src.points.y(i)), y = t.applyY(src.points.x(i), src.points.y(i));
                    int j = dst.index.nearestWithin(x, y, cut);
                    if (j >= 0) {
                        ax[m] = src.points.x(i);
                        ay[m] = src.points.y(i);
                        bx[m] = dst.points.x(j);
                        by[m] = dst.points.y(j);
                        ww[m] = w[i];
                        m++;
                    }
                }
                if (m < 3) {
                    return t;
                }
                RigidTransform next = Procrustes.fitWeighted(ax, ay, bx, by, ww, m);
                if (next == null) {
                    return t;
                }
                boolean still = Math.abs(next.angle() - t.angle()) < 1e-7 && Math.abs(next.tx() - t.tx()) < 1e-5
                        && Math.abs(next.ty() - t.ty()) < 1e-5;
                t = next;
                if (still) {
                    break;
                }
            }
        }
        return t;
    }
}
