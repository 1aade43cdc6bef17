package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class HistogramRowsTest {
    /** Sparse histograms in percent, as FPFH's are; {@code negative} mixes in values below zero. */
    private static double[] histograms(java.util.Random r, int n, int bins, boolean negative) {
        double[] h = new double[n * bins];
        for (int i = 0; i < h.length; i++) {
            h[i] = r.nextDouble() < 0.6 ? 0 : 100 * r.nextDouble() * (negative && r.nextInt(5) == 0 ? -1 : 1);
        }
        return h;
    }

    @Test
    void aRowHoldsTheDistancesOfEachPairToTheBit() {
        java.util.Random r = new java.util.Random(11);
        int bins = 25;
        for (boolean negative : new boolean[] {false, true}) {
            double[] f1 = histograms(r, 30, bins, negative), f2 = histograms(r, 50, bins, negative);
            // a subset in a shuffled order: a row follows its members' order
            int[] members = {7, 3, 49, 0, 12, 12, 31, 8, 20, 44, 1};
            for (HistogramDistance d : HistogramDistance.values()) {
                HistogramRows rows = new HistogramRows(f2, members, bins, d);
                double[] out = new double[members.length + 3];
                for (int a = 0; a < 30; a++) {
                    rows.row(f1, a * bins, out);
                    for (int m = 0; m < members.length; m++) {
                        double pair = d.between(f1, a * bins, f2, members[m] * bins, bins);
                        assertEquals(Double.doubleToRawLongBits(pair), Double.doubleToRawLongBits(out[m]),
                                d + " negative=" + negative + " " + a + " " + m);
                    }
                }
            }
        }
    }

    @Test
    void emptyHistogramsAreAtDistanceZero() {
        double[] zero = new double[2 * 5];
        HistogramRows rows = new HistogramRows(zero, new int[] {0, 1}, 5, HistogramDistance.CHI_SQUARE);
        double[] out = new double[2];
        rows.row(zero, 5, out);
        assertEquals(0.0, out[0], 0);
        assertEquals(0.0, out[1], 0);
    }
}
