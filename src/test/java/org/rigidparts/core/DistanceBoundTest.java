package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class DistanceBoundTest {
    /** A noisy circle: points along a curve, as a hull gives them, with integer and fractional coordinates. */
    private static PointSet ring(int n, long seed) {
        Random r = new Random(seed);
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            double a = 2 * Math.PI * i / n;
            x[i] = 150 + 100 * Math.cos(a) + r.nextGaussian();
            y[i] = 120 + 80 * Math.sin(a) + r.nextGaussian();
            if (i % 3 == 0) {
                x[i] = Math.rint(x[i]);
                y[i] = Math.rint(y[i]);
            }
        }
        return new PointSet(x, y);
    }

    private static double nearest2(PointSet p, double x, double y) {
        double best = Double.POSITIVE_INFINITY;
        for (int i = 0; i < p.size(); i++) {
            double dx = p.x(i) - x, dy = p.y(i) - y;
            best = Math.min(best, dx * dx + dy * dy);
        }
        return best;
    }

    @Test
    void theBoundNeverExceedsTheTruncatedDistanceAndIsTightOnAndFarFromTheCurve() {
        PointSet p = ring(400, 1);
        Random q = new Random(2);
        for (double cap : new double[] {0.7, 3, 12}) {
            DistanceBound b = new DistanceBound(p, cap, cap / 4);
            int tight = 0;
            for (int t = 0; t < 20000; t++) {
                double x = q.nextDouble() * 320 - 10, y = q.nextDouble() * 280 - 20;
                double truth = Math.min(nearest2(p, x, y), cap * cap);
                double lower = b.at(x, y);
                assertTrue(lower <= truth, "cap " + cap + " at " + x + "," + y + ": " + lower + " > " + truth);
                tight += truth - lower <= 0.5 * cap * cap ? 1 : 0;
            }
            // mostly far from the curve (bound = cap^2) or near it: the bound is useful almost everywhere
            assertTrue(tight > 19000, "cap " + cap + ": " + tight);
        }
    }

    @Test
    void aSureAnswerAgreesWithAnInclusiveQueryAndMostAnswersAreSure() {
        PointSet p = ring(400, 3);
        GridIndex index = new GridIndex(p, 2);
        Random q = new Random(4);
        for (double cap : new double[] {1, 4, 9}) {
            DistanceBound b = new DistanceBound(p, cap, cap / 4);
            int unsure = 0, n = 20000;
            for (int t = 0; t < n; t++) {
                double x = q.nextDouble() * 320 - 10, y = q.nextDouble() * 280 - 20;
                if (t % 4 == 0) {
                    // right on a point, and at exactly the cap's distance from one
                    int i = q.nextInt(p.size());
                    x = p.x(i) + (t % 8 == 0 ? 0 : cap);
                    y = p.y(i);
                }
                int sure = b.within(x, y);
                if (sure < 0) {
                    unsure++;
                } else {
                    assertEquals(index.anyWithin(x, y, cap), sure == 1, "cap " + cap + " at " + x + "," + y);
                }
            }
            assertTrue(unsure < 0.25 * n, "cap " + cap + ": " + unsure + " unsure");
        }
    }

    @Test
    void placesBeyondTheRasterAreFarAndNaNIsLeftToTheQuery() {
        PointSet p = ring(100, 5);
        DistanceBound b = new DistanceBound(p, 2, 0.5);
        assertEquals(0, b.within(-1e6, 5));
        // beyond the raster on every side, at infinity and at NaN the bound is the cap's square
        double[][] beyond = {{1e6, 1e6}, {-1e6, 5}, {5, -1e300}, {50, 1e300}, {Double.NEGATIVE_INFINITY, 0},
            {0, Double.POSITIVE_INFINITY}, {Double.NaN, 5}, {5, Double.NaN}};
        for (double[] at : beyond) {
            assertEquals(4, b.at(at[0], at[1]), 1e-6, at[0] + "," + at[1]);
        }
        assertEquals(-1, b.within(Double.NaN, 5));
        DistanceBound empty = new DistanceBound(new PointSet(new double[0], new double[0]), 2, 0.5);
        assertEquals(0, empty.within(0, 0));
    }

    @Test
    void aHugeExtentGetsCoarserCellsNotAHugeRaster() {
        PointSet p = new PointSet(new double[] {0, 1e6}, new double[] {0, 1e6});
        DistanceBound b = new DistanceBound(p, 1, 0.25);
        assertTrue(b.within(1e6, 1e6 + 0.1) != 0, "a place next to a point is never surely far");
        assertTrue(b.at(5e5, 5e5) <= 1);
        assertThrows(IllegalArgumentException.class, () -> new DistanceBound(p, 0, 1));
    }

    @Test
    void theSureInsideThresholdIsTheLargestFloatPassingTheQuotientTest() {
        Random r = new Random(21);
        for (int t = 0; t < 2000; t++) {
            double limit = t == 0 ? 0 : Math.pow(10, r.nextDouble() * 8 - 3) * (t % 5 == 0 ? 1 : r.nextDouble());
            float f = DistanceBound.largestFloatAtMost(limit);
            assertTrue(f / DistanceBound.FLOAT_SAFETY <= limit, "f passes: " + limit);
            assertTrue(Math.nextUp(f) / DistanceBound.FLOAT_SAFETY > limit, "the next float fails: " + limit);
        }
        assertEquals(Float.NEGATIVE_INFINITY, DistanceBound.largestFloatAtMost(-1), 0.0);
    }
}
