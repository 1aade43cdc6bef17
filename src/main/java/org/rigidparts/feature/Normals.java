package org.rigidparts.feature;

import org.rigidparts.core.Neighbourhoods;
import org.rigidparts.core.PointSet;

/**
 * Point normals by PCA of each neighbourhood (thesis 4.1.1, after Hoppe et
 * al.): the normal is the eigenvector of the smaller eigenvalue of the 2x2
 * covariance of the point and its neighbours, in closed form.
 */
public final class Normals {
    private final double[] nx;
    private final double[] ny;

    private Normals(double[] nx, double[] ny) {
        this.nx = nx;
        this.ny = ny;
    }

    public double x(int i) {
        return nx[i];
    }

    public double y(int i) {
        return ny[i];
    }

    public int size() {
        return nx.length;
    }

    public static Normals estimate(PointSet p, Neighbourhoods nb) {
        int n = p.size();
        double[] nx = new double[n], ny = new double[n];
        for (int i = 0; i < n; i++) {
            int k = nb.count(i);
            double sx = p.x(i), sy = p.y(i);
            for (int m = 0; m < k; m++) {
                int j = nb.neighbour(i, m);
                sx += p.x(j);
                sy += p.y(j);
            }
            double cx = sx / (k + 1), cy = sy / (k + 1);
            double dx0 = p.x(i) - cx, dy0 = p.y(i) - cy;
            double a = dx0 * dx0, b = dx0 * dy0, c = dy0 * dy0;
            for (int m = 0; m < k; m++) {
                int j = nb.neighbour(i, m);
                double dx = p.x(j) - cx, dy = p.y(j) - cy;
                a += dx * dx;
                b += dx * dy;
                c += dy * dy;
            }
            // Major axis angle of [[a b][b c]] (thesis eq. 4.3); the normal is perpendicular to it.
            double tangent = 0.5 * Math.atan2(2 * b, a - c);
            if (k == 0) {
                tangent = 0; // an isolated point has no direction: any unit vector will do
            }
            nx[i] = -Math.sin(tangent);
            ny[i] = Math.cos(tangent);
        }
        return new Normals(nx, ny);
    }

    /**
     * Global flipping (thesis 4.1.1, eq. 4.4): a breadth-first walk over the
     * neighbourhood graph turns every normal to agree (non-negative dot
     * product) with the normal it was reached from. Each connected part of
     * the graph starts from its lowest-index point, keeping its normal.
     */
    public Normals oriented(Neighbourhoods nb) {
        int n = nx.length;
        double[] ox = nx.clone(), oy = ny.clone();
        boolean[] seen = new boolean[n];
        int[] queue = new int[n];
        for (int s = 0; s < n; s++) {
            if (seen[s]) {
                continue;
            }
            int head = 0, tail = 0;
            queue[tail++] = s;
            seen[s] = true;
            while (head < tail) {
                int i = queue[head++];
                for (int m = 0; m < nb.count(i); m++) {
                    int j = nb.neighbour(i, m);
                    if (!seen[j]) {
                        if (ox[i] * ox[j] + oy[i] * oy[j] < 0) {
                            ox[j] = -ox[j];
                            oy[j] = -oy[j];
                        }
                        seen[j] = true;
                        queue[tail++] = j;
                    }
                }
            }
        }
        return new Normals(ox, oy);
    }
}
