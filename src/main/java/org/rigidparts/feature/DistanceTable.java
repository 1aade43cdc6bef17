package org.rigidparts.feature;

/**
 * Histogram distances between every pose-1 and every pose-2 point, computed
 * once. The discovery matches the unassigned points again after each part
 * and for each first part it starts from; with the table, each of those
 * matchings is a scan of numbers instead of a histogram comparison per pair.
 * Only for working sets small enough that the table stays a few MB.
 *
 * <p>Points whose histograms are the same to the bit share one row or one
 * column: a hull of pixels has many stretches of the same local shape
 * (on ArticulatedBody3 333 distinct histograms among 378 per pose, so 0.78
 * of the table's entries). The same inputs give the same distance, so
 * every entry is the number a table of all points would hold.
 */
final class DistanceTable implements FeatureMatcher.PairDistance {
    /** Most entries kept: 2.5 million doubles are 20 MB. */
    static final long MAX_ENTRIES = 2_500_000L;

    private final double[] table;
    /** Columns of the table: the distinct pose-2 histograms. */
    private final int columns;
    /** Each pose-1 point's row and each pose-2 point's column. */
    private final int[] rowOf;
    private final int[] columnOf;

    private DistanceTable(double[] table, int columns, int[] rowOf, int[] columnOf) {
        this.table = table;
        this.columns = columns;
        this.rowOf = rowOf;
        this.columnOf = columnOf;
    }

    /** The table, or null when it would exceed {@link #MAX_ENTRIES}. */
    static DistanceTable of(Descriptors d1, Descriptors d2, HistogramDistance distance) {
        int bins = d1.bins;
        int n1 = d1.histograms.length / bins, n2 = d2.histograms.length / bins;
        if ((long) n1 * n2 > MAX_ENTRIES) {
            return null;
        }
        int[] rowOf = new int[n1], columnOf = new int[n2];
        int[] rows = distinct(d1.histograms, n1, bins, rowOf);
        int[] cols = distinct(d2.histograms, n2, bins, columnOf);
        double[] t = new double[rows.length * cols.length];
        HistogramRows byColumn = new HistogramRows(d2.histograms, cols, bins, distance);
        double[] row = new double[cols.length];
        for (int a = 0; a < rows.length; a++) {
            byColumn.row(d1.histograms, rows[a] * bins, row);
            System.arraycopy(row, 0, t, a * cols.length, cols.length);
        }
        return new DistanceTable(t, cols.length, rowOf, columnOf);
    }

    /**
     * The first histogram of each group that is the same to the bit, in
     * index order; {@code groupOf[i]} gets histogram i's group.
     */
    static int[] distinct(double[] histograms, int n, int bins, int[] groupOf) {
        java.util.HashMap<org.rigidparts.core.MemoKey, Integer> seen = new java.util.HashMap<>(2 * n);
        org.rigidparts.core.IntList first = new org.rigidparts.core.IntList(n);
        int[][] noArrays = new int[0][];
        for (int i = 0; i < n; i++) {
            // a key compares its numbers bit for bit
            org.rigidparts.core.MemoKey key = new org.rigidparts.core.MemoKey(noArrays,
                    java.util.Arrays.copyOfRange(histograms, i * bins, (i + 1) * bins));
            Integer g = seen.putIfAbsent(key, first.size());
            if (g == null) {
                groupOf[i] = first.size();
                first.add(i);
            } else {
                groupOf[i] = g;
            }
        }
        return first.toArray();
    }

    /** The table's columns of these pose-2 points, for {@link #row}. */
    int[] columnsOf(int[] points2) {
        int[] c = new int[points2.length];
        for (int k = 0; k < c.length; k++) {
            c[k] = columnOf[points2[k]];
        }
        return c;
    }

    /** out[k] = the distance from pose-1 point a to the pose-2 point of column {@code columns[k]}. */
    void row(int a, int[] columns, double[] out) {
        int base = rowOf[a] * this.columns;
        for (int k = 0; k < columns.length; k++) {
            out[k] = table[base + columns[k]];
        }
    }

    @Override
    public double between(int a, int b) {
        return table[rowOf[a] * columns + columnOf[b]];
    }
}
