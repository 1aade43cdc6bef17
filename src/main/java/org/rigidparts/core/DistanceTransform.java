package org.rigidparts.core;

/**
 * Exact squared Euclidean distance transform of a binary grid, in linear
 * time: a pass down each column, then the lower envelope of parabolas along
 * each row (Felzenszwalb and Huttenlocher, Theory of Computing 2012).
 */
public final class DistanceTransform {
    /**
     * Where a squared distance saturates: no seed, or one at least this far.
     * Callers compare with a few dozen; ints keep a 9,000 px square's
     * distances in a third of a gigabyte.
     */
    public static final int FAR = Integer.MAX_VALUE / 2;

    private DistanceTransform() {
    }

    /**
     * The squared distance of every cell to the nearest seed, a cell whose
     * {@code grid} value is {@code seedValue}, with the cells beyond the
     * grid's border counted as seeds when {@code borderIsSeed}; at most
     * {@link #FAR}.
     */
    public static int[] squared(boolean[] grid, boolean seedValue, int width, int height, boolean borderIsSeed) {
        if (grid.length != (long) width * height) {
            throw new IllegalArgumentException("grid " + width + " x " + height + " has " + (long) width * height
                    + " cells, not " + grid.length);
        }
        int[] d = new int[grid.length];
        for (int x = 0; x < width; x++) {
            long run = borderIsSeed ? 0 : FAR;
            for (int y = 0; y < height; y++) {
                int i = y * width + x;
                run = grid[i] == seedValue ? 0 : Math.min(FAR, run + 1);
                d[i] = (int) run;
            }
            run = borderIsSeed ? 0 : FAR;
            for (int y = height - 1; y >= 0; y--) {
                int i = y * width + x;
                run = grid[i] == seedValue ? 0 : Math.min(FAR, run + 1);
                d[i] = (int) Math.min(d[i], run);
            }
        }
        int n = width + (borderIsSeed ? 2 : 0), shift = borderIsSeed ? 1 : 0;
        long[] f = new long[n];
        int[] apex = new int[n];
        double[] from = new double[n + 1];
        for (int y = 0; y < height; y++) {
            int row = y * width;
            for (int x = 0; x < width; x++) {
                long run = d[row + x];
                f[x + shift] = run >= FAR ? FAR : run * run;
            }
            if (borderIsSeed) {
                f[0] = 0;
                f[n - 1] = 0;
            }
            envelope(f, n, apex, from, d, row, shift, width);
        }
        return d;
    }

    /**
     * Squared distance along one line, min over p of f[p] + (q - p)^2,
     * written into {@code out[row + q - shift]} for the grid's own cells.
     */
    private static void envelope(long[] f, int n, int[] apex, double[] from, int[] out, int row, int shift,
            int width) {
        int k = -1;
        for (int q = 0; q < n; q++) {
            if (f[q] >= FAR) {
                continue;
            }
            double s = Double.NEGATIVE_INFINITY;
            while (k >= 0) {
                int p = apex[k];
                s = ((f[q] + (double) q * q) - (f[p] + (double) p * p)) / (2.0 * (q - p));
                if (s > from[k]) {
                    break;
                }
                k--;
            }
            k++;
            apex[k] = q;
            from[k] = k == 0 ? Double.NEGATIVE_INFINITY : s;
            from[k + 1] = Double.POSITIVE_INFINITY;
        }
        for (int x = 0; x < width; x++) {
            out[row + x] = FAR;
        }
        if (k < 0) {
            return;
        }
        int j = 0;
        for (int x = 0; x < width; x++) {
            int q = x + shift;
            while (from[j + 1] < q) {
                j++;
            }
            long dq = q - apex[j];
            out[row + x] = (int) Math.min(FAR, f[apex[j]] + dq * dq);
        }
    }
}
