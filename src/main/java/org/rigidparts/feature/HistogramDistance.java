package org.rigidparts.feature;

/**
 * Distances between feature histograms (thesis 4.1.4, eq. 4.9-4.11).
 * Histograms are stored in percent per feature block, so that the thesis's
 * rule for empty bins, "replace a zero by 1" in a division or logarithm,
 * acts like one count.
 */
public enum HistogramDistance {
    /** Squared Euclidean distance, eq. 4.9. */
    L2,
    /** Chi-square, eq. 4.10; an empty denominator is replaced by 1. */
    CHI_SQUARE,
    /**
     * Symmetric Kullback-Leibler (eq. 4.11) with the sign fixed:
     * sum (a - b) ln(a / b), which is never negative; the text's |a - b|
     * would make every bin with a < b count negatively. Empty bins are
     * replaced by 1 in both factors, which keeps every term non-negative.
     */
    KL;

    public double between(double[] a, int offA, double[] b, int offB, int bins) {
        double s = 0;
        switch (this) {
            case L2:
                for (int k = 0; k < bins; k++) {
                    s += l2(a[offA + k], b[offB + k]);
                }
                return s;
            case CHI_SQUARE:
                for (int k = 0; k < bins; k++) {
                    s += chiSquare(a[offA + k], b[offB + k]);
                }
                return s;
            case KL:
                for (int k = 0; k < bins; k++) {
                    s += kl(a[offA + k], b[offB + k]);
                }
                return s;
            default:
                throw new IllegalStateException();
        }
    }

    private static double l2(double x, double y) {
        double d = x - y;
        return d * d;
    }

    /** An empty denominator is replaced by 1. */
    private static double chiSquare(double x, double y) {
        double d = x - y;
        double sum = x + y;
        return d * d / (sum == 0 ? 1 : sum);
    }

    private static double kl(double x, double y) {
        double xs = x == 0 ? 1 : x, ys = y == 0 ? 1 : y;
        return (xs - ys) * Math.log(xs / ys);
    }

    /**
     * The bins in use of each histogram, bit k for bin k, or null when a
     * histogram has more than 64 bins. A bin empty in both histograms adds
     * exactly zero to each distance (0 for L2 and chi-square, (1 - 1) ln 1
     * for KL), so {@link #between(double[], int, double[], int, long)} skips
     * it; a third to a half of the bins of a typical histogram are in use.
     */
    public static long[] usedBins(double[] histograms, int bins) {
        if (bins > 64) {
            return null;
        }
        int n = histograms.length / bins;
        long[] used = new long[n];
        for (int i = 0; i < n; i++) {
            long m = 0;
            for (int k = 0; k < bins; k++) {
                if (histograms[i * bins + k] != 0) {
                    m |= 1L << k;
                }
            }
            used[i] = m;
        }
        return used;
    }

    /**
     * The same number as {@link #between(double[], int, double[], int, int)}
     * to the bit: the bins set in {@code used} (the union of both
     * histograms' {@link #usedBins}) are summed in the same order, and the
     * bins left out add exactly zero, which leaves a sum of non-negative
     * terms unchanged.
     */
    public double between(double[] a, int offA, double[] b, int offB, long used) {
        double s = 0;
        switch (this) {
            case L2:
                for (long m = used; m != 0; m &= m - 1) {
                    int k = Long.numberOfTrailingZeros(m);
                    s += l2(a[offA + k], b[offB + k]);
                }
                return s;
            case CHI_SQUARE:
                for (long m = used; m != 0; m &= m - 1) {
                    int k = Long.numberOfTrailingZeros(m);
                    s += chiSquare(a[offA + k], b[offB + k]);
                }
                return s;
            case KL:
                for (long m = used; m != 0; m &= m - 1) {
                    int k = Long.numberOfTrailingZeros(m);
                    s += kl(a[offA + k], b[offB + k]);
                }
                return s;
            default:
                throw new IllegalStateException();
        }
    }

    public static HistogramDistance parse(String s) {
        switch (s.toUpperCase(java.util.Locale.ROOT).replace("-", "").replace("_", "")) {
            case "L2":
            case "EUCLIDEAN":
                return L2;
            case "CHI2":
            case "CHISQUARE":
                return CHI_SQUARE;
            case "KL":
            case "KULLBACKLEIBLER":
                return KL;
            default:
                throw new IllegalArgumentException("unknown histogram distance \"" + s + "\"; use L2, chi2 or KL");
        }
    }
}
