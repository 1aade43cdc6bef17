package org.rigidparts.eval;

import java.util.Arrays;

/**
 * Optimal one-to-one assignment (Kuhn-Munkres with potentials, O(n^3)).
 * Rectangular problems are padded with zero-gain cells.
 */
public final class Hungarian {
    private Hungarian() {
    }

    /**
     * Assignment maximising the total gain. Returns, for each row, the column
     * it is assigned to, or -1 when the row gets a padding column.
     */
    public static int[] maximize(double[][] gain) {
        int rows = gain.length;
        int cols = rows == 0 ? 0 : gain[0].length;
        int n = Math.max(rows, cols);
        if (n == 0) {
            return new int[0];
        }
        double max = 0;
        for (double[] r : gain) {
            for (double v : r) {
                max = Math.max(max, v);
            }
        }
        double[][] cost = new double[n][n];
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                double g = (i < rows && j < cols) ? gain[i][j] : 0;
                cost[i][j] = max - g;
            }
        }
        int[] colOfRow = minimize(cost);
        int[] out = new int[rows];
        for (int i = 0; i < rows; i++) {
            out[i] = colOfRow[i] < cols ? colOfRow[i] : -1;
        }
        return out;
    }

    /** Assignment of a square cost matrix minimising the total cost; returns the column of each row. */
    public static int[] minimize(double[][] cost) {
        int n = cost.length;
        // 1-based arrays as in the classic potential formulation.
        double[] u = new double[n + 1], v = new double[n + 1];
        int[] p = new int[n + 1], way = new int[n + 1];
        for (int i = 1; i <= n; i++) {
            p[0] = i;
            int j0 = 0;
            double[] minv = new double[n + 1];
            Arrays.fill(minv, Double.POSITIVE_INFINITY);
            boolean[] used = new boolean[n + 1];
            do {
                used[j0] = true;
                int i0 = p[j0], j1 = 0;
                double delta = Double.POSITIVE_INFINITY;
                for (int j = 1; j <= n; j++) {
                    if (!used[j]) {
                        double cur = cost[i0 - 1][j - 1] - u[i0] - v[j];
                        if (cur < minv[j]) {
                            minv[j] = cur;
                            way[j] = j0;
                        }
                        if (minv[j] < delta) {
                            delta = minv[j];
                            j1 = j;
                        }
                    }
                }
                for (int j = 0; j <= n; j++) {
                    if (used[j]) {
                        u[p[j]] += delta;
                        v[j] -= delta;
                    } else {
                        minv[j] -= delta;
                    }
                }
                j0 = j1;
            } while (p[j0] != 0);
            do {
                int j1 = way[j0];
                p[j0] = p[j1];
                j0 = j1;
            } while (j0 != 0);
        }
        int[] colOfRow = new int[n];
        for (int j = 1; j <= n; j++) {
            colOfRow[p[j] - 1] = j - 1;
        }
        return colOfRow;
    }
}
