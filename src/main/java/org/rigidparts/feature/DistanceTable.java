package org.rigidparts.feature;

/**
 * Histogram distances between every pose-1 and every pose-2 point, computed
 * once. The discovery matches the unassigned points again after each part
 * and for each first part it starts from; with the table, each of those
 * matchings is a scan of numbers instead of a histogram comparison per pair.
 * Only for working sets small enough that the table stays a few MB.
 */
final class DistanceTable implements FeatureMatcher.PairDistance {
    /** Most entries kept: 2.5 million doubles are 20 MB. */
    static final long MAX_ENTRIES = 2_500_000L;

    private final double[] table;
    private final int n2;

    private DistanceTable(double[] table, int n2) {
        this.table = table;
        this.n2 = n2;
    }

    /** The table, or null when it would exceed {@link #MAX_ENTRIES}. */
    static DistanceTable of(Descriptors d1, Descriptors d2, HistogramDistance distance) {
        int bins = d1.bins;
        int n1 = d1.histograms.length / bins, n2 = d2.histograms.length / bins;
        if ((long) n1 * n2 > MAX_ENTRIES) {
            return null;
        }
        double[] t = new double[n1 * n2];
        HistogramRows rows = new HistogramRows(d2.histograms, org.rigidparts.core.IntList.range(n2), bins, distance);
        double[] row = new double[n2];
        for (int a = 0; a < n1; a++) {
            rows.row(d1.histograms, a * bins, row);
            System.arraycopy(row, 0, t, a * n2, n2);
        }
        return new DistanceTable(t, n2);
    }

    @Override
    public double between(int a, int b) {
        return table[a * n2 + b];
    }
}
