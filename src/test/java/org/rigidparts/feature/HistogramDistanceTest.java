package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class HistogramDistanceTest {
    @Test
    void knownValuesAndEmptyBins() {
        double[] a = {50, 50, 0}, b = {25, 25, 50};
        assertEquals(625 + 625 + 2500, HistogramDistance.L2.between(a, 0, b, 0, 3), 1e-12);
        assertEquals(625 / 75.0 * 2 + 2500 / 50.0, HistogramDistance.CHI_SQUARE.between(a, 0, b, 0, 3), 1e-12);
        double kl = 2 * 25 * Math.log(2) + (1 - 50) * Math.log(1 / 50.0);
        assertEquals(kl, HistogramDistance.KL.between(a, 0, b, 0, 3), 1e-12);
        double[] zero = {0, 0, 0};
        assertEquals(0, HistogramDistance.CHI_SQUARE.between(zero, 0, zero, 0, 3), 0);
        assertEquals(0, HistogramDistance.KL.between(zero, 0, zero, 0, 3), 0);
    }

    @Test
    void klIsNeverNegative() {
        java.util.Random r = new java.util.Random(3);
        for (int t = 0; t < 1000; t++) {
            double[] a = new double[8], b = new double[8];
            for (int k = 0; k < 8; k++) {
                a[k] = r.nextBoolean() ? 0 : r.nextDouble() * 3;
                b[k] = r.nextBoolean() ? 0 : r.nextDouble() * 3;
            }
            assertTrue(HistogramDistance.KL.between(a, 0, b, 0, 8) >= 0);
        }
    }

    @Test
    void skippingBinsEmptyInBothGivesTheSameNumberToTheBit() {
        java.util.Random r = new java.util.Random(5);
        int bins = 25, n = 40;
        double[] h = new double[n * bins];
        for (int i = 0; i < h.length; i++) {
            // sparse, as FPFH histograms are: most bins empty, the rest in percent
            h[i] = r.nextDouble() < 0.6 ? 0 : 100 * r.nextDouble();
        }
        long[] used = HistogramDistance.usedBins(h, bins);
        for (HistogramDistance d : HistogramDistance.values()) {
            for (int a = 0; a < n; a++) {
                for (int b = 0; b < n; b++) {
                    double full = d.between(h, a * bins, h, b * bins, bins);
                    double skipped = d.between(h, a * bins, h, b * bins, used[a] | used[b]);
                    assertEquals(Double.doubleToRawLongBits(full), Double.doubleToRawLongBits(skipped),
                            d + " " + a + " " + b);
                }
            }
        }
        assertEquals(null, HistogramDistance.usedBins(new double[65], 65), "no mask beyond 64 bins");
    }

    @Test
    void parsesTheNamesOfTheThesis() {
        assertEquals(HistogramDistance.L2, HistogramDistance.parse("Euclidean"));
        assertEquals(HistogramDistance.CHI_SQUARE, HistogramDistance.parse("chi2"));
        assertEquals(HistogramDistance.KL, HistogramDistance.parse("Kullback-Leibler"));
        assertThrows(IllegalArgumentException.class, () -> HistogramDistance.parse("cosine"));
    }
}
