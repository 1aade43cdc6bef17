package org.rigidparts.eval;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

class HungarianTest {
    @Test
    void smallKnownProblems() {
        assertArrayEquals(new int[] {1, 0, 2}, Hungarian.minimize(new double[][] {{4, 1, 3}, {2, 0, 5}, {3, 2, 2}}));
        assertArrayEquals(new int[] {1, 0}, Hungarian.maximize(new double[][] {{1, 9}, {8, 7}}));
        // more rows than columns: one row goes unassigned
        assertArrayEquals(new int[] {-1, 0, 1}, Hungarian.maximize(new double[][] {{1, 1}, {5, 0}, {0, 5}}));
        assertArrayEquals(new int[] {2}, Hungarian.maximize(new double[][] {{1, 2, 3}}));
    }

    @Test
    void matchesBruteForceOnRandomMatrices() {
        Random r = new Random(7);
        for (int t = 0; t < 200; t++) {
            int n = 1 + r.nextInt(6);
            double[][] c = new double[n][n];
            for (double[] row : c) {
                for (int j = 0; j < n; j++) {
                    row[j] = r.nextInt(20);
                }
            }
            int[] a = Hungarian.minimize(c);
            double got = 0;
            for (int i = 0; i < n; i++) {
                got += c[i][a[i]];
            }
            assertEquals(brute(c, 0, new boolean[n]), got, 1e-9);
        }
    }

    private static double brute(double[][] c, int row, boolean[] used) {
        if (row == c.length) {
            return 0;
        }
        double best = Double.POSITIVE_INFINITY;
        for (int j = 0; j < c.length; j++) {
            if (!used[j]) {
                used[j] = true;
                best = Math.min(best, c[row][j] + brute(c, row + 1, used));
                used[j] = false;
            }
        }
        return best;
    }
}
