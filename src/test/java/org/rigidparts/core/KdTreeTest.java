package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

class KdTreeTest {
    /** The lowest index among the nearest points other than {@code exclude} within the bound, or -1. */
    private static int bruteForce(PointSet p, double qx, double qy, int exclude, double maxDistance) {
        int best = -1;
        double bestD2 = maxDistance * maxDistance;
        for (int i = 0; i < p.size(); i++) {
            double dx = p.x(i) - qx, dy = p.y(i) - qy, d2 = dx * dx + dy * dy;
            if (i != exclude && (d2 < bestD2 || (d2 == bestD2 && best < 0))) {
                bestD2 = d2;
                best = i;
            }
        }
        return best;
    }

    /** n points at integer places in [0, width) x [0, height): many share a place. */
    private static PointSet integerPoints(Random r, int n, int width, int height) {
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = r.nextInt(width);
            y[i] = r.nextInt(height);
        }
        return new PointSet(x, y);
    }

    @Test
    void nearestIsTheLowestIndexAmongTiesOnIntegerPoints() {
        // integer points on a small grid of values, with duplicates: many queries meet ties
        Random r = new Random(3);
        int n = 700;
        PointSet p = integerPoints(r, n, 40, 25);
        KdTree tree = new KdTree(p);
        KdTree.Query reused = new KdTree.Query(); // one object for every query, as ICP passes it
        for (int t = 0; t < 2000; t++) {
            double qx = r.nextInt(60) - 10, qy = r.nextInt(45) - 10;
            int exclude = t % 3 == 0 ? r.nextInt(n) : -1;
            int expected = bruteForce(p, qx, qy, exclude, Double.POSITIVE_INFINITY);
            assertEquals(expected, tree.nearest(qx, qy, exclude, Double.POSITIVE_INFINITY), "query " + qx + "," + qy);
            assertEquals(expected, tree.nearest(qx, qy, exclude, Double.POSITIVE_INFINITY, reused));
        }
    }

    @Test
    void boundedQueriesFindNothingBeyondTheBoundAndIncludeIt() {
        PointSet p = new PointSet(new double[] {0, 10, 10}, new double[] {0, 0, 0});
        KdTree tree = new KdTree(p);
        assertEquals(-1, tree.nearest(5, 4, -1, 6.0));
        assertEquals(0, tree.nearest(3, 4, -1, 5.0)); // exactly at the bound
        assertEquals(1, tree.nearest(10, 0, 0, 1.0)); // the duplicate with the lower index
        assertEquals(2, tree.nearest(10, 0, 1, 1.0));
        Random r = new Random(5);
        PointSet q = new PointSet(new double[] {1, 2, 3}, new double[] {1, 2, 3});
        KdTree.Query reused = new KdTree.Query();
        for (int t = 0; t < 100; t++) {
            double qx = r.nextDouble() * 6 - 1, qy = r.nextDouble() * 6 - 1, bound = r.nextDouble() * 3;
            assertEquals(bruteForce(q, qx, qy, -1, bound), new KdTree(q).nearest(qx, qy, -1, bound));
            assertEquals(bruteForce(q, qx, qy, -1, bound), new KdTree(q).nearest(qx, qy, -1, bound, reused));
        }
    }

    @Test
    void hullPointsWithFarQueries() {
        // a circle of points: queries far outside and at the empty centre
        int n = 2000;
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = 500 + 400 * Math.cos(2 * Math.PI * i / n);
            y[i] = 500 + 300 * Math.sin(2 * Math.PI * i / n);
        }
        PointSet p = new PointSet(x, y);
        KdTree tree = new KdTree(p);
        Random r = new Random(7);
        for (int t = 0; t < 1000; t++) {
            double qx = r.nextDouble() * 3000 - 1000, qy = r.nextDouble() * 3000 - 1000;
            assertEquals(bruteForce(p, qx, qy, -1, Double.POSITIVE_INFINITY),
                    tree.nearest(qx, qy, -1, Double.POSITIVE_INFINITY));
        }
    }

    @Test
    void aGuessNeverChangesTheAnswer() {
        Random r = new Random(11);
        int n = 500;
        PointSet p = integerPoints(r, n, 30, 30);
        KdTree tree = new KdTree(p);
        KdTree.Query reused = new KdTree.Query();
        for (int t = 0; t < 2000; t++) {
            double qx = r.nextDouble() * 40 - 5, qy = r.nextDouble() * 40 - 5;
            int guess = t % 4 == 0 ? -1 : r.nextInt(n);
            int expected = tree.nearest(qx, qy, -1, Double.POSITIVE_INFINITY);
            assertEquals(expected, tree.nearestFrom(qx, qy, guess));
            assertEquals(expected, tree.nearestFrom(qx, qy, guess, reused));
        }
    }

    @Test
    void emptyAndSingleSets() {
        assertEquals(-1, new KdTree(new PointSet(new double[0], new double[0])).nearest(0, 0, -1,
                Double.POSITIVE_INFINITY));
        KdTree one = new KdTree(new PointSet(new double[] {4}, new double[] {2}));
        assertEquals(0, one.nearest(100, -7, -1, Double.POSITIVE_INFINITY));
        assertEquals(-1, one.nearest(100, -7, 0, Double.POSITIVE_INFINITY));
    }
}
