package org.rigidparts.feature;

import org.rigidparts.core.IntList;

/**
 * Reciprocal feature matching (thesis 4.2.1, 4.3.2): pose-1 point a and
 * pose-2 point b correspond when b has the most similar histogram to a's
 * among the pose-2 candidates and a the most similar to b's among the pose-1
 * candidates. Ties go to the lower index, so the result is deterministic.
 */
public final class FeatureMatcher {
    private FeatureMatcher() {
    }

    /**
     * @param f1 descriptors of pose 1, {@code bins} per point
     * @param cand1 the pose-1 points that may match (indices into f1)
     */
    public static Correspondences reciprocal(double[] f1, int[] cand1, double[] f2, int[] cand2, int bins,
            HistogramDistance distance) {
        HistogramRows rows = new HistogramRows(f2, cand2, bins, distance);
        return reciprocal((a, out) -> rows.row(f1, cand1[a] * bins, out), cand1, cand2);
    }

    /** The distance between pose-1 point a and pose-2 point b. */
    interface PairDistance {
        double between(int a, int b);
    }

    /** As above, with the distances from {@code distance}, e.g. a {@link DistanceTable}. */
    static Correspondences reciprocal(int[] cand1, int[] cand2, PairDistance distance) {
        return reciprocal((a, out) -> {
            int pa = cand1[a];
            for (int b = 0; b < out.length; b++) {
                out[b] = distance.between(pa, cand2[b]);
            }
        }, cand1, cand2);
    }

    /** As above, read from a table: each candidate's column is looked up once, not once per row. */
    static Correspondences reciprocal(int[] cand1, int[] cand2, DistanceTable table) {
        int[] columns = table.columnsOf(cand2);
        return reciprocal((a, out) -> table.row(cand1[a], columns, out), cand1, cand2);
    }

    /** Fills {@code out} with the distances from the a-th pose-1 candidate to every pose-2 candidate. */
    private interface Row {
        void fill(int a, double[] out);
    }

    private static Correspondences reciprocal(Row rows, int[] cand1, int[] cand2) {
        int n1 = cand1.length, n2 = cand2.length;
        int[] best12 = new int[n1];
        double[] best12d = new double[n1];
        int[] best21 = new int[n2];
        double[] best21d = new double[n2];
        java.util.Arrays.fill(best12d, Double.POSITIVE_INFINITY);
        java.util.Arrays.fill(best21d, Double.POSITIVE_INFINITY);
        java.util.Arrays.fill(best12, -1);
        java.util.Arrays.fill(best21, -1);
        double[] row = new double[n2];
        for (int a = 0; a < n1; a++) {
            rows.fill(a, row);
            for (int b = 0; b < n2; b++) {
                double d = row[b];
                if (d < best12d[a]) {
                    best12d[a] = d;
                    best12[a] = b;
                }
                if (d < best21d[b]) {
                    best21d[b] = d;
                    best21[b] = a;
                }
            }
        }
        IntList s = new IntList(), t = new IntList();
        for (int a = 0; a < n1; a++) {
            int b = best12[a];
            if (b >= 0 && best21[b] == a) {
                s.add(cand1[a]);
                t.add(cand2[b]);
            }
        }
        return Correspondences.of(s, t);
    }

    /**
     * The "unique" histograms of thesis 4.1.3: those whose distance to the
     * mean histogram lies outside mean +- one standard deviation of all such
     * distances. Returns the indices among {@code cand}.
     */
    public static int[] unique(double[] f, int[] cand, int bins, HistogramDistance distance) {
        int n = cand.length;
        if (n == 0) {
            return new int[0];
        }
        double[] mean = new double[bins];
        for (int i : cand) {
            for (int b = 0; b < bins; b++) {
                mean[b] += f[i * bins + b] / n;
            }
        }
        double[] d = new double[n];
        double sum = 0;
        for (int k = 0; k < n; k++) {
            d[k] = distance.between(f, cand[k] * bins, mean, 0, bins);
            sum += d[k];
        }
        double mu = sum / n, var = 0;
        for (double v : d) {
            var += (v - mu) * (v - mu) / n;
        }
        double sigma = Math.sqrt(var);
        IntList out = new IntList();
        for (int k = 0; k < n; k++) {
            if (Math.abs(d[k] - mu) > sigma) {
                out.add(cand[k]);
            }
        }
        return out.toArray();
    }
}
