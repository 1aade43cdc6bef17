package org.rigidparts.feature;

import org.rigidparts.core.Neighbourhoods;
import org.rigidparts.core.PointSet;

/**
 * Fast Point Feature Histograms in 2D (thesis 4.1.2-4.1.5, after Rusu et al.).
 * For a pair of points the source is the one whose normal makes the smaller
 * angle with the line between them; with u = n_s, v = d x u (the z axis, up
 * to sign) and w = u x v, the features are phi = u . d / |d| and
 * theta = atan2(w . n_t, u . n_t). alpha = v . n_t is 0 in the plane and is
 * left out (see {@link HistogramLayout}).
 *
 * <p>The thesis skips global normal flipping in 2D (4.2.4), which leaves each
 * normal's sign arbitrary and the features above unstable under rotation.
 * With unoriented normals we therefore fix the signs per pair from the
 * geometry alone: u is turned so that phi >= 0 and n_t so that u . n_t >= 0,
 * which gives phi in [0, 1] and theta in [-90, 90] degrees, invariant under
 * rotation. With oriented normals the signs are kept and the full ranges used.
 *
 * <p>SPFH(p) bins the pairs of p with each neighbour; FPFH(p) = SPFH(p) +
 * (1/k) sum SPFH(p_k) / |p - p_k| (eq. 4.6). Each feature block is then
 * scaled to sum to 100, so histograms of points with different neighbour
 * counts compare.
 */
public final class Fpfh {
    private Fpfh() {
    }

    /** Descriptors of all points, {@code bins} values per point, row-major. */
    public static double[] compute(PointSet p, Normals normals, boolean oriented, Neighbourhoods nb,
            HistogramLayout layout, int q) {
        int n = p.size();
        int bins = layout.bins(q);
        double[] spfh = new double[n * bins];
        for (int i = 0; i < n; i++) {
            for (int m = 0; m < nb.count(i); m++) {
                int j = nb.neighbour(i, m);
                addPair(p, normals, oriented, i, j, layout, q, spfh, i * bins);
            }
        }
        double[] fpfh = new double[n * bins];
        for (int i = 0; i < n; i++) {
            int k = nb.count(i);
            for (int b = 0; b < bins; b++) {
                fpfh[i * bins + b] = spfh[i * bins + b];
            }
            for (int m = 0; m < k; m++) {
                int j = nb.neighbour(i, m);
                double w = nb.distance(i, m);
                double scale = 1.0 / (k * Math.max(w, 1e-9));
                for (int b = 0; b < bins; b++) {
                    fpfh[i * bins + b] += scale * spfh[j * bins + b];
                }
            }
            normalize(fpfh, i * bins, layout, q);
        }
        return fpfh;
    }

    /** The two informative features of an ordered pair, {phi, theta}. */
    static double[] pairFeatures(PointSet p, Normals normals, boolean oriented, int i, int j) {
        double dx = p.x(j) - p.x(i), dy = p.y(j) - p.y(i);
        double len = Math.hypot(dx, dy);
        if (len == 0) {
            return null;
        }
        dx /= len;
        dy /= len;
        double nix = normals.x(i), niy = normals.y(i), njx = normals.x(j), njy = normals.y(j);
        // the source is the point whose normal is closer in angle to the connecting line
        double ai = Math.abs(nix * dx + niy * dy), aj = Math.abs(njx * dx + njy * dy);
        if (aj > ai) {
            double t;
            t = nix; nix = njx; njx = t;
            t = niy; niy = njy; njy = t;
            dx = -dx;
            dy = -dy;
        }
        double phi = nix * dx + niy * dy;
        if (!oriented) {
            if (phi < 0) {
                nix = -nix;
                niy = -niy;
                phi = -phi;
            }
            if (nix * njx + niy * njy < 0) {
                njx = -njx;
                njy = -njy;
            }
        }
        // v = d x u is (0, 0, vz); w = u x v = (uy vz, -ux vz, 0)
        double vz = dx * niy - dy * nix;
        double s = vz >= 0 ? 1 : -1;
        double wx = niy * s, wy = -nix * s;
        double theta = Math.atan2(wx * njx + wy * njy, nix * njx + niy * njy);
        return new double[] {phi, theta};
    }

    private static void addPair(PointSet p, Normals normals, boolean oriented, int i, int j,
            HistogramLayout layout, int q, double[] h, int off) {
        double[] f = pairFeatures(p, normals, oriented, i, j);
        if (f == null) {
            return;
        }
        int bPhi = oriented ? interval(f[0], -1, 1, q) : interval(f[0], 0, 1, q);
        int bTheta = oriented ? interval(f[1], -Math.PI, Math.PI, q) : interval(f[1], -Math.PI / 2, Math.PI / 2, q);
        if (layout == HistogramLayout.JOINT) {
            // thesis eq. 4.7 weights the i-th feature by 2^(i-1), which is a mixed-radix index only
            // for q = 2; q^(i-1) is meant
            h[off + bPhi + q * bTheta] += 1;
        } else {
            h[off + bPhi] += 1;
            h[off + q + bTheta] += 1;
        }
    }

    static int interval(double v, double min, double max, int q) {
        int b = (int) Math.floor((v - min) / (max - min) * q);
        return b < 0 ? 0 : (b >= q ? q - 1 : b);
    }

    private static void normalize(double[] h, int off, HistogramLayout layout, int q) {
        if (layout == HistogramLayout.JOINT) {
            scale(h, off, q * q);
        } else {
            scale(h, off, q);
            scale(h, off + q, q);
        }
    }

    private static void scale(double[] h, int off, int len) {
        double s = 0;
        for (int b = 0; b < len; b++) {
            s += h[off + b];
        }
        if (s > 0) {
            for (int b = 0; b < len; b++) {
                h[off + b] *= 100.0 / s;
            }
        }
    }
}
