package org.rigidparts.feature;

/**
 * The distances from one histogram to each of many, a row at a time, the
 * same numbers to the bit as {@link HistogramDistance#between}. The many
 * are stored bin by bin, one array per bin, so a row is built bin after bin,
 * each bin a plain loop over the histograms that the JIT compiles to vector
 * instructions; a distance per pair walks a histogram's bins one by one
 * instead. (Loops over arrays at the same index vectorize; with the bins in
 * one array at an offset, Java 17's compiler left them scalar, 3 times
 * slower.) Every distance still adds its bins' terms in ascending bin order,
 * so the sums are those of {@code between}.
 *
 * <p>Where the one histogram's bin is empty, a chi-square term depends on
 * the other histogram alone; those terms are made once here. KL takes a
 * logarithm per term, which does not vectorize: its rows are filled pair by
 * pair.
 */
final class HistogramRows {
    private final HistogramDistance distance;
    private final int bins;
    private final int count;
    /** Bin k of histogram m at [k][m]. */
    private final double[][] byBin;
    /** The chi-square term of bin k of histogram m against an empty bin, at [k][m]. */
    private final double[][] emptyTerm;
    /** Whether no value is negative: a non-empty bin then never meets an empty denominator. */
    private final boolean nonNegative;
    private final double[] histograms;
    private final int[] members;
    /** The bins in use of each member (see HistogramDistance#usedBins), for KL; null beyond 64 bins. */
    private final long[] used;

    /**
     * @param histograms {@code bins} values per histogram
     * @param members the histograms of a row, in its order (indices into {@code histograms})
     */
    HistogramRows(double[] histograms, int[] members, int bins, HistogramDistance distance) {
        this.distance = distance;
        this.bins = bins;
        this.count = members.length;
        this.histograms = histograms;
        this.members = members;
        byBin = new double[bins][count];
        boolean positive = true;
        for (int m = 0; m < count; m++) {
            int off = members[m] * bins;
            for (int k = 0; k < bins; k++) {
                double v = histograms[off + k];
                byBin[k][m] = v;
                positive &= v >= 0;
            }
        }
        nonNegative = positive;
        long[] all = distance == HistogramDistance.KL ? HistogramDistance.usedBins(histograms, bins) : null;
        if (all != null) {
            used = new long[count];
            for (int m = 0; m < count; m++) {
                used[m] = all[members[m]];
            }
        } else {
            used = null;
        }
        emptyTerm = distance == HistogramDistance.CHI_SQUARE ? new double[bins][count] : null;
        if (emptyTerm != null) {
            for (int k = 0; k < bins; k++) {
                for (int m = 0; m < count; m++) {
                    emptyTerm[k][m] = HistogramDistance.CHI_SQUARE.between(ZERO, 0, byBin[k], m, 1);
                }
            }
        }
    }

    private static final double[] ZERO = {0.0};

    /**
     * out[m] = the distance from histogram h (bins from {@code off}) to
     * member m, for every member; {@code out} holds at least as many.
     */
    void row(double[] h, int off, double[] out) {
        java.util.Arrays.fill(out, 0, count, 0.0);
        if (distance == HistogramDistance.KL || !nonNegative) {
            long mine = used == null ? 0
                    : HistogramDistance.usedBins(java.util.Arrays.copyOfRange(h, off, off + bins), bins)[0];
            for (int m = 0; m < count; m++) {
                out[m] = used == null ? distance.between(h, off, histograms, members[m] * bins, bins)
                        : distance.between(h, off, histograms, members[m] * bins, mine | used[m]);
            }
            return;
        }
        for (int k = 0; k < bins; k++) {
            double x = h[off + k];
            double[] col = byBin[k];
            if (distance == HistogramDistance.L2) {
                for (int m = 0; m < count; m++) {
                    double d = x - col[m];
                    out[m] += d * d;
                }
            } else if (x > 0) {
                // x + y >= x > 0: the term needs no guard against an empty denominator
                for (int m = 0; m < count; m++) {
                    double y = col[m];
                    double d = x - y;
                    out[m] += d * d / (x + y);
                }
            } else if (x == 0) {
                double[] empty = emptyTerm[k];
                for (int m = 0; m < count; m++) {
                    out[m] += empty[m];
                }
            } else {
                for (int m = 0; m < count; m++) {
                    out[m] += distance.between(h, off + k, col, m, 1);
                }
            }
        }
    }
}
