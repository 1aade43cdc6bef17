package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class GridIndexTest {
    private static PointSet random(int n, long seed, double extent) {
        Random r = new Random(seed);
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = Math.floor(r.nextDouble() * extent);
            y[i] = Math.floor(r.nextDouble() * extent);
        }
        return new PointSet(x, y);
    }

    private static double d2(PointSet p, int i, double x, double y) {
        return (p.x(i) - x) * (p.x(i) - x) + (p.y(i) - y) * (p.y(i) - y);
    }

    @Test
    void nearestAgreesWithBruteForceInsideAndOutsideTheGrid() {
        PointSet p = random(500, 1, 300);
        Random q = new Random(2);
        for (double cell : new double[] {1, 7, 40, 1000}) {
            GridIndex index = new GridIndex(p, cell);
            for (int t = 0; t < 300; t++) {
                double x = q.nextDouble() * 600 - 150, y = q.nextDouble() * 600 - 150;
                double best = Double.POSITIVE_INFINITY;
                for (int i = 0; i < p.size(); i++) {
                    best = Math.min(best, d2(p, i, x, y));
                }
                assertEquals(best, d2(p, index.nearest(x, y), x, y), 1e-9, "cell " + cell);
            }
        }
    }

    @Test
    void farQueriesOverAHullWithEmptyInsideGiveTheSameIndexAsBruteForce() {
        // points on a circle, integer coordinates, so that ties happen: far queries walk many empty rings
        int n = 400;
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = Math.round(200 + 150 * Math.cos(2 * Math.PI * i / n));
            y[i] = Math.round(200 + 150 * Math.sin(2 * Math.PI * i / n));
        }
        PointSet p = new PointSet(x, y);
        GridIndex index = new GridIndex(p, 2);
        Random q = new Random(5);
        for (int t = 0; t < 500; t++) {
            double qx = Math.round(q.nextDouble() * 1400 - 500), qy = Math.round(q.nextDouble() * 1400 - 500);
            int expected = -1;
            for (int i = 0; i < n; i++) {
                if (expected < 0 || d2(p, i, qx, qy) < d2(p, expected, qx, qy)) {
                    expected = i; // the lowest index among equally near points
                }
            }
            assertEquals(expected, index.nearest(qx, qy), "query " + qx + ", " + qy);
        }
    }

    @Test
    void boundedNearestIsTheNearestWhenCloseEnoughAndNoneOtherwise() {
        PointSet p = random(400, 4, 300);
        Random q = new Random(5);
        for (double cell : new double[] {1, 7, 40}) {
            GridIndex index = new GridIndex(p, cell);
            for (int t = 0; t < 400; t++) {
                double x = q.nextDouble() * 900 - 300, y = q.nextDouble() * 900 - 300;
                double limit = q.nextDouble() * 30;
                int nearest = index.nearest(x, y);
                boolean close = d2(p, nearest, x, y) <= limit * limit;
                int bounded = index.nearestWithin(x, y, limit);
                assertEquals(close ? nearest : -1, bounded, "cell " + cell);
                assertEquals(close, index.anyWithin(x, y, limit));
            }
        }
    }

    @Test
    void everyCellStorageGivesTheSameAnswersAsBruteForce() {
        // integer coordinates, so equal distances and the lower-index rule are put to the test
        PointSet p = random(400, 11, 300);
        // cells of 1 px: a hash table (90,000 cells); 2 px: fine cells in an array; 10 px: a plain array
        agreeWithBruteForce(p, new GridIndex(p, 1), new GridIndex(p, 2), new GridIndex(p, 10));
        // 2,000 points: 90,000 cells of 1 px are fewer than 48 per point, so an array again
        PointSet denser = random(2000, 13, 300);
        agreeWithBruteForce(denser, new GridIndex(denser, 1));
    }

    private static void agreeWithBruteForce(PointSet p, GridIndex... indices) {
        Random q = new Random(12);
        for (int t = 0; t < 600; t++) {
            double x = Math.floor(q.nextDouble() * 400 - 50), y = Math.floor(q.nextDouble() * 400 - 50);
            double limit = t % 2 == 0 ? q.nextDouble() * 8 : q.nextDouble() * 60;
            int nearest = 0;
            for (int i = 1; i < p.size(); i++) {
                if (d2(p, i, x, y) < d2(p, nearest, x, y)) {
                    nearest = i; // strict: the lowest index among the nearest
                }
            }
            int within = d2(p, nearest, x, y) <= limit * limit ? nearest : -1;
            int count = 0;
            for (int i = 0; i < p.size(); i++) {
                count += d2(p, i, x, y) <= limit * limit ? 1 : 0;
            }
            for (GridIndex index : indices) {
                String what = "cell " + index.cellSize() + " at (" + x + ", " + y + ") within " + limit;
                assertEquals(nearest, index.nearest(x, y), what);
                assertEquals(within, index.nearestWithin(x, y, limit), what);
                int[] found = {0};
                index.forEachWithin(x, y, limit, i -> found[0]++);
                assertEquals(count, found[0], what);
            }
        }
    }

    @Test
    void aFineGridOverAWideSparseCanvasAnswersLikeBruteForce() {
        // a thin ring 20,000 px across: four cells per point would make cells of about 100 px
        PointSet ring = CurveDistanceTest.circle(10_000, 1, 0);
        GridIndex index = new GridIndex(ring, 2);
        assertEquals(2, index.cellSize(), 0, "the cells keep the size asked for");
        Random q = new Random(8);
        for (int t = 0; t < 300; t++) {
            // near the ring, and far inside and outside it
            double ang = q.nextDouble() * 2 * Math.PI, rad = t % 3 == 0 ? q.nextDouble() * 14_000 : 10_000 + q.nextGaussian() * 20;
            double x = 100 + rad * Math.cos(ang), y = 100 + rad * Math.sin(ang);
            int best = 0;
            for (int i = 1; i < ring.size(); i++) {
                if (d2(ring, i, x, y) < d2(ring, best, x, y)) {
                    best = i;
                }
            }
            assertEquals(d2(ring, best, x, y), d2(ring, index.nearest(x, y), x, y), 1e-6);
            double limit = q.nextDouble() * 60;
            assertEquals(d2(ring, best, x, y) <= limit * limit, index.anyWithin(x, y, limit));
            java.util.Set<Integer> found = new java.util.HashSet<>();
            double radius = q.nextDouble() * 80;
            index.forEachWithin(x, y, radius, found::add);
            int expected = 0;
            for (int i = 0; i < ring.size(); i++) {
                expected += d2(ring, i, x, y) <= radius * radius ? 1 : 0;
            }
            assertEquals(expected, found.size());
        }
    }

    @Test
    void tiesGoToTheLowerIndexHoweverTheCellsAreSwept() {
        // four points at distance 5 from (10, 10), listed so that the lowest index lies in the last cell swept
        PointSet p = new PointSet(new double[] {10, 15, 5, 10}, new double[] {15, 10, 10, 5});
        for (double cell : new double[] {1, 3, 20}) {
            GridIndex index = new GridIndex(p, cell);
            assertEquals(0, index.nearest(10, 10), "cell " + cell);
            assertEquals(0, index.nearestWithin(10, 10, 5), "cell " + cell);
            assertEquals(1, index.nearestExcluding(10, 10, 0), "cell " + cell);
            assertEquals(-1, index.nearestWithin(10, 10, 4.9), "cell " + cell);
        }
    }

    @Test
    void boundedQueriesBesideTheGridFindNothingAndVisitNothing() {
        PointSet p = random(200, 5, 100);
        GridIndex index = new GridIndex(p, 2);
        assertEquals(-1, index.nearestWithin(-50, 50, 10));
        assertEquals(-1, index.nearestWithin(500, 500, 10));
        int[] count = {0};
        index.forEachWithin(-50, 50, 10, i -> count[0]++);
        index.forEachWithin(500, 40, 10, i -> count[0]++);
        assertEquals(0, count[0]);
    }

    @Test
    void nearestExcludingSkipsTheQueryPoint() {
        PointSet p = new PointSet(new double[] {0, 5, 20}, new double[] {0, 0, 0});
        GridIndex index = new GridIndex(p, 2);
        assertEquals(1, index.nearestExcluding(0, 0, 0));
        assertEquals(0, index.nearest(0, 0));
        assertEquals(-1, new GridIndex(new PointSet(new double[] {1}, new double[] {1}), 1).nearestExcluding(1, 1, 0));
    }

    @Test
    void radiusQueryFindsExactlyThePointsWithinTheRadius() {
        PointSet p = random(800, 3, 200);
        GridIndex index = new GridIndex(p, 6);
        Random q = new Random(4);
        for (int t = 0; t < 100; t++) {
            double x = q.nextDouble() * 200, y = q.nextDouble() * 200, r = q.nextDouble() * 30;
            boolean[] found = new boolean[p.size()];
            index.forEachWithin(x, y, r, i -> found[i] = true);
            for (int i = 0; i < p.size(); i++) {
                assertEquals(d2(p, i, x, y) <= r * r, found[i]);
            }
        }
    }

    @Test
    void emptySetHasNoNeighbours() {
        GridIndex index = new GridIndex(new PointSet(new double[0], new double[0]), 1);
        assertEquals(-1, index.nearest(3, 4));
        int[] count = {0};
        index.forEachWithin(0, 0, 10, i -> count[0]++);
        assertEquals(0, count[0]);
        assertTrue(index.cellSize() > 0);
    }
}
