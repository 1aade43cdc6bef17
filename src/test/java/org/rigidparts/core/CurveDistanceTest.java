package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class CurveDistanceTest {
    /** A circle of radius rad sampled every {@code step} px of arc, starting at angle {@code phase}. */
    static PointSet circle(double rad, double step, double phase) {
        int n = (int) Math.round(2 * Math.PI * rad / step);
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            double t = phase + 2 * Math.PI * i / n;
            x[i] = 100 + rad * Math.cos(t);
            y[i] = 100 + rad * Math.sin(t);
        }
        return new PointSet(x, y);
    }

    @Test
    void aQueryBetweenTwoSamplesLiesOnTheCurveNotHalfASpacingAway() {
        // samples 9 px apart; a query on the line midway between two of them
        PointSet line = new PointSet(new double[] {0, 9, 18, 27, 36}, new double[] {0, 0, 0, 0, 0});
        CurveDistance c = new CurveDistance(line, 20);
        assertEquals(0, c.distance(13.5, 0), 1e-9);
        assertEquals(2.0, c.distance(13.5, 2.0), 1e-9);
        // the nearest sample is 4.5 px away
        assertEquals(4.5, Math.hypot(13.5 - 9, 0), 1e-9);
        double[] foot = new double[2];
        c.foot(13.5, 2.0, foot);
        assertEquals(13.5, foot[0], 1e-9);
        assertEquals(0, foot[1], 1e-9);
    }

    @Test
    void aSubsetsCurveIsTheCurveOfTheSubsetsPoints() {
        // two rings, one inside the other, so that members near the gaps have neighbours outside the subset
        PointSet outer = circle(60, 4, 0.1), inner = circle(52, 5, 0.2);
        int n = outer.size() + inner.size();
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            PointSet from = i < outer.size() ? outer : inner;
            int k = i < outer.size() ? i : i - outer.size();
            x[i] = from.x(k);
            y[i] = from.y(k);
        }
        PointSet all = new PointSet(x, y);
        CurveDistance whole = new CurveDistance(all, 12);
        java.util.Random r = new java.util.Random(3);
        IntList pick = new IntList();
        for (int i = 0; i < n; i++) {
            if (r.nextDouble() < 0.6) {
                pick.add(i);
            }
        }
        int[] members = pick.toArray();
        CurveDistance fast = whole.subset(members), fresh = new CurveDistance(all.subset(members), 12);
        for (int q = 0; q < 500; q++) {
            double qx = 30 + 140 * r.nextDouble(), qy = 30 + 140 * r.nextDouble();
            assertEquals(fresh.distance(qx, qy), fast.distance(qx, qy), 0.0);
            assertEquals(fresh.distanceAtMost(qx, qy, 5), fast.distanceAtMost(qx, qy, 5), 0.0);
        }
    }

    @Test
    void cappedDistanceAgreesBelowTheCapAndIsInfiniteAbove() {
        PointSet ring = circle(60, 8, 0.3);
        CurveDistance c = new CurveDistance(ring, 24);
        java.util.Random r = new java.util.Random(7);
        for (int t = 0; t < 500; t++) {
            double x = r.nextDouble() * 300 - 50, y = r.nextDouble() * 300 - 50, cap = r.nextDouble() * 20;
            double d = c.distance(x, y);
            double capped = c.distanceAtMost(x, y, cap);
            if (d <= cap) {
                assertEquals(d, capped, 1e-12);
            } else {
                assertEquals(Double.POSITIVE_INFINITY, capped);
            }
        }
    }

    @Test
    void resamplingATracedHullLeavesASmallResidual() {
        // the same circle traced at two different phases, as two poses of a traced hull are
        PointSet a = circle(60, 9, 0), b = circle(60, 9, 0.07);
        CurveDistance cb = new CurveDistance(b, 27);
        double worstCurve = 0, worstNearest = 0;
        for (int i = 0; i < a.size(); i++) {
            worstCurve = Math.max(worstCurve, cb.distance(a.x(i), a.y(i)));
            int q = cb.index().nearest(a.x(i), a.y(i));
            worstNearest = Math.max(worstNearest, Math.hypot(b.x(q) - a.x(i), b.y(q) - a.y(i)));
        }
        // chord sagitta 9^2 / (8 * 60) = 0.17 px, while the nearest sample is up to 4 px away
        assertTrue(worstCurve < 0.2, "curve distance " + worstCurve);
        assertTrue(worstNearest > 3.5, "nearest-sample distance " + worstNearest);
    }

    @Test
    void roughnessIsTheChordSagittaOfASmoothHull() {
        assertEquals(0, new CurveDistance(new PointSet(new double[] {0, 5, 10, 15}, new double[] {0, 0, 0, 0}), 12)
                .roughness(), 1e-12);
        // a circle of radius 40 sampled every 8 px: a point lies s^2 / 8R = 0.2 px off the chord
        // through its neighbours (2s apart): (2s)^2 / 8R = 0.8 px
        double r = new CurveDistance(circle(40, 8, 0), 24).roughness();
        assertEquals(16.0 * 16.0 / (8 * 40), r, 0.05);
    }

    @Test
    void aGapWiderThanTheReachIsNotBridged() {
        PointSet two = new PointSet(new double[] {0, 30}, new double[] {0, 0});
        CurveDistance c = new CurveDistance(two, 10);
        assertEquals(15, c.distance(15, 0), 1e-9);
    }

    @Test
    void aBoundedQueryAgreesWithTheFullDistanceNearAndFarFromTheCurve() {
        // queries around and beyond the box of the samples: the bounded query looks only as far as
        // the curve could still be within cap, and skips the grid beyond the box, yet must answer
        // as the unbounded distance does
        PointSet ring = circle(40, 6, 0.3);
        double reach = 15;
        CurveDistance c = new CurveDistance(ring, reach);
        java.util.Random r = new java.util.Random(7);
        double[] foot = new double[2], full = new double[2];
        for (int q = 0; q < 20_000; q++) {
            double qx = 100 + 130 * (2 * r.nextDouble() - 1), qy = 100 + 130 * (2 * r.nextDouble() - 1);
            double cap = q % 2 == 0 ? 4 : 0.5 + 30 * r.nextDouble();
            double d = c.distance(qx, qy);
            assertEquals(d <= cap ? d : Double.POSITIVE_INFINITY, c.distanceAtMost(qx, qy, cap), 0.0);
            int near = c.foot(qx, qy, full);
            int got = c.footWithin(qx, qy, cap, foot);
            if (d <= cap) {
                assertEquals(near, got);
                assertEquals(full[0], foot[0], 0.0);
                assertEquals(full[1], foot[1], 0.0);
            } else {
                assertTrue(got == -1 || got == near);
            }
        }
    }

    /**
     * The bounded query looks only as far as the curve's longest segment
     * allows: on a line sampled every 2 px with one gap of 9 px bridged
     * (reach 10), the queries over the long segment's middle, where the
     * nearest sample is farthest from the curve, still find the curve within
     * the cap, and a subset that bridges a longer gap does too.
     */
    @Test
    void aBoundedQueryFindsTheCurveOverItsLongestSegment() {
        int n = 40;
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = 2 * i + (i >= 20 ? 7 : 0); // 38 -> 47: the one long segment
            y[i] = 0;
        }
        PointSet line = new PointSet(x, y);
        CurveDistance whole = new CurveDistance(line, 10);
        int[] members = new int[n - 2];
        for (int i = 0, k = 0; i < n; i++) {
            if (i != 20 && i != 21) {
                members[k++] = i; // leaves 38 -> 51, bridged at 13 px with reach 14 below
            }
        }
        CurveDistance sub = new CurveDistance(line, 14).subset(members);
        java.util.Random r = new java.util.Random(13);
        for (CurveDistance c : new CurveDistance[] {whole, sub}) {
            for (int q = 0; q < 5_000; q++) {
                double qx = 36 + 18 * r.nextDouble(), qy = 6 * (2 * r.nextDouble() - 1);
                double cap = q % 3 == 0 ? Math.abs(qy) + 1e-6 : 4 * r.nextDouble();
                double d = c.distance(qx, qy);
                assertEquals(d <= cap ? d : Double.POSITIVE_INFINITY, c.distanceAtMost(qx, qy, cap), 0.0,
                        "query " + qx + "," + qy + " cap " + cap);
            }
            // right over the middle of the long segment, half a pixel off it
            double mid = c == whole ? 42.5 : 44.5;
            assertEquals(0.5, c.distanceAtMost(mid, 0.5, 0.6), 1e-12);
        }
    }

    /**
     * A guess changes no answer: queries that walk in small steps, as a
     * point does while its motion is refitted, each given the last answer
     * (or a random sample, or -1), give the same sample, foot and distance
     * as the plain queries, on a whole curve, on a subset's curve, and with
     * duplicate samples and points exactly half a spacing from two samples.
     */
    @Test
    void aGuessGivesTheSameAnswerAsTheSearch() {
        PointSet ring = circle(50, 6, 0.3);
        // a duplicate sample and a line with samples on whole pixels, 4 px apart
        int n = ring.size() + 12;
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < ring.size(); i++) {
            x[i] = ring.x(i);
            y[i] = ring.y(i);
        }
        x[ring.size()] = ring.x(0);
        y[ring.size()] = ring.y(0);
        for (int k = 1; k < 12; k++) {
            x[ring.size() + k] = 20 + 4 * k;
            y[ring.size() + k] = 20;
        }
        CurveDistance whole = new CurveDistance(new PointSet(x, y), 14);
        int[] members = new int[n / 2];
        for (int k = 0; k < members.length; k++) {
            members[k] = 2 * k;
        }
        java.util.Random r = new java.util.Random(11);
        for (CurveDistance c : new CurveDistance[] {whole, whole.subset(members)}) {
            int size = c.points().size();
            for (int walk = 0; walk < 200; walk++) {
                double qx = 10 + 160 * r.nextDouble(), qy = 10 + 160 * r.nextDouble();
                if (walk % 4 == 0) {
                    // half-way between two samples of the line, on a whole or half pixel
                    qx = 22 + 2 * r.nextInt(20);
                    qy = 20 + 0.5 * r.nextInt(4);
                }
                int[] near = {-1};
                int last = -1;
                double cap = 1 + 6 * r.nextDouble();
                for (int step = 0; step < 20; step++) {
                    double[] want = new double[2], got = new double[2];
                    int plain = c.footWithin(qx, qy, cap, want);
                    int guess = step % 5 == 4 ? r.nextInt(size) : last;
                    int found = c.footWithin(qx, qy, cap, got, guess);
                    assertEquals(plain, found);
                    if (plain >= 0) {
                        assertEquals(want[0], got[0], 0.0);
                        assertEquals(want[1], got[1], 0.0);
                    }
                    assertEquals(c.distanceAtMost(qx, qy, cap), c.distanceAtMost(qx, qy, cap, near, 0), 0.0);
                    assertEquals(plain, near[0]);
                    last = found;
                    qx += 0.7 * r.nextGaussian();
                    qy += 0.7 * r.nextGaussian();
                }
            }
        }
    }
}
