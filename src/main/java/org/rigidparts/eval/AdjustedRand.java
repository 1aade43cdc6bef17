package org.rigidparts.eval;

/** The adjusted Rand index of two labelings (Hubert and Arabie), from their contingency table. */
public final class AdjustedRand {
    private AdjustedRand() {
    }

    /** Labels are small non-negative ints; both arrays have one entry per item. */
    public static double index(int[] a, int[] b) {
        if (a.length != b.length) {
            throw new IllegalArgumentException("labelings differ in length");
        }
        int n = a.length;
        if (n < 2) {
            return 1.0;
        }
        int ma = 0, mb = 0;
        for (int i = 0; i < n; i++) {
            ma = Math.max(ma, a[i]);
            mb = Math.max(mb, b[i]);
        }
        long[][] table = new long[ma + 1][mb + 1];
        long[] rowSum = new long[ma + 1], colSum = new long[mb + 1];
        for (int i = 0; i < n; i++) {
            table[a[i]][b[i]]++;
            rowSum[a[i]]++;
            colSum[b[i]]++;
        }
        double sumCells = 0, sumRows = 0, sumCols = 0;
        for (long[] row : table) {
            for (long c : row) {
                sumCells += pairs(c);
            }
        }
        for (long r : rowSum) {
            sumRows += pairs(r);
        }
        for (long c : colSum) {
            sumCols += pairs(c);
        }
        double expected = sumRows * sumCols / pairs(n);
        double maxIndex = 0.5 * (sumRows + sumCols);
        if (maxIndex == expected) {
            return 1.0; // both labelings trivial in the same way
        }
        return (sumCells - expected) / (maxIndex - expected);
    }

    private static double pairs(long k) {
        return k * (k - 1) / 2.0;
    }
}
