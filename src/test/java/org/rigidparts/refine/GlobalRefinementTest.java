package org.rigidparts.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.rigidparts.core.PointSet;
import org.rigidparts.TwoBars;
import org.rigidparts.core.RigidTransform;

/** Refinements of {@link TwoBars}. */
class GlobalRefinementTest {
    static final double JOINT_X = TwoBars.JOINT_X;

    static PointSet[] bars(double degrees, int[][] truth) {
        return TwoBars.make(degrees, truth);
    }

    private static GlobalRefinement refinement(PointSet[] p) {
        return new GlobalRefinement(p[0], p[1], 1.5, 2.0, 3.0, 0.5, 5, 10, 10, 0);
    }

    @Test
    void aFusionKeepsThePartsEachSegmentationGotRight() {
        int[][] truth = new int[2][];
        PointSet[] p = bars(30, truth);
        GlobalRefinement g = refinement(p);
        RigidTransform turn = RigidTransform.rotationAbout(Math.toRadians(30), JOINT_X, 0);
        int[] all1 = new int[truth[0].length], all2 = new int[truth[1].length];
        java.util.Arrays.fill(all1, 1);
        java.util.Arrays.fill(all2, 1);
        // one search found only the first bar, another only the second
        GlobalRefinement.Result first = g.refine(all1, all2, new RigidTransform[] {null, RigidTransform.IDENTITY});
        GlobalRefinement.Result second = g.refine(all1, all2, new RigidTransform[] {null, turn});
        assertEquals(1, first.partCount());
        assertEquals(1, second.partCount());
        GlobalRefinement.Result fused = g.fuse(first, second);
        assertEquals(2, fused.partCount());
        assertTrue(fused.energy < Math.min(first.energy, second.energy),
                fused.energy + " against " + first.energy + " and " + second.energy);
        assertTrue(fused.explained > 0.99, "explained " + fused.explained);
        int wrong = 0;
        for (int i = 0; i < truth[0].length; i++) {
            // the fused labels are those of the first segmentation (1) and the second's (2), as the truth's
            if (Math.abs(p[0].x(i) - JOINT_X) > 4 && fused.labels1[i] != truth[0][i]) {
                wrong++;
            }
        }
        assertEquals(0, wrong);
    }

    @Test
    void pointsGoToThePartWhoseMotionExplainsThem() {
        int[][] truth = new int[2][];
        PointSet[] p = bars(30, truth);
        // the detection put 30 px of the second bar into the first and left some points unassigned
        int[] l1 = truth[0].clone(), l2 = truth[1].clone();
        for (int i = 0; i < l1.length; i++) {
            if (p[0].x(i) >= JOINT_X && p[0].x(i) < JOINT_X + 30) {
                l1[i] = 1;
            }
            if (i % 7 == 0) {
                l1[i] = 0;
            }
        }
        RigidTransform turn = RigidTransform.rotationAbout(Math.toRadians(30), JOINT_X, 0);
        GlobalRefinement.Result r = refinement(p).refine(l1, l2,
                new RigidTransform[] {null, RigidTransform.IDENTITY, turn});
        assertEquals(2, r.partCount());
        int wrong = 0;
        for (int i = 0; i < l1.length; i++) {
            // near the joint both motions explain a point; judge the rest
            if (Math.abs(p[0].x(i) - JOINT_X) > 4 && r.labels1[i] != truth[0][i]) {
                wrong++;
            }
        }
        assertEquals(0, wrong);
        assertTrue(r.explained > 0.99, "explained " + r.explained);
    }

    @Test
    void piecesOfOnePartMerge() {
        int[][] truth = new int[2][];
        PointSet[] p = bars(25, truth);
        // the first bar came out as two parts with slightly different motions
        int[] l1 = truth[0].clone(), l2 = truth[1].clone();
        for (int i = 0; i < l1.length; i++) {
            if (truth[0][i] == 2) {
                l1[i] = 3;
            } else if (p[0].x(i) < 50) {
                l1[i] = 2;
            }
        }
        for (int j = 0; j < l2.length; j++) {
            l2[j] = l1[j];
        }
        RigidTransform turn = RigidTransform.rotationAbout(Math.toRadians(25), JOINT_X, 0);
        RigidTransform[] m = {null, new RigidTransform(0.004, 0.3, -0.2), new RigidTransform(-0.003, -0.2, 0.3), turn};
        GlobalRefinement.Result r = refinement(p).refine(l1, l2, m);
        assertEquals(2, r.partCount());
        assertEquals(r.mapping[1], r.mapping[2]);
        assertEquals(0, r.motions[r.mapping[1]].angleDegrees(), 0.1);
        assertEquals(25, r.motions[r.mapping[3]].angleDegrees(), 0.1);
    }

    @Test
    void partsTurnedTenDegreesApartStayApart() {
        int[][] truth = new int[2][];
        PointSet[] p = bars(10, truth);
        RigidTransform turn = RigidTransform.rotationAbout(Math.toRadians(10), JOINT_X, 0);
        GlobalRefinement.Result r = refinement(p).refine(truth[0], truth[1],
                new RigidTransform[] {null, RigidTransform.IDENTITY, turn});
        assertEquals(2, r.partCount());
    }

    /** A dense circle of radius 50 about (100, 100), plus in pose 1 a stretch of 30 points at (sx, y). */
    private static PointSet[] circleWithStretch(double sx) {
        int n = 314, extra = 30;
        double[] x1 = new double[n + extra], y1 = new double[n + extra];
        for (int i = 0; i < n; i++) {
            double a = 2 * Math.PI * i / n;
            x1[i] = 100 + 50 * Math.cos(a);
            y1[i] = 100 + 50 * Math.sin(a);
        }
        for (int k = 0; k < extra; k++) {
            x1[n + k] = sx + k;
            y1[n + k] = 100;
        }
        return new PointSet[] {new PointSet(x1, y1),
                new PointSet(java.util.Arrays.copyOf(x1, n), java.util.Arrays.copyOf(y1, n))};
    }

    @Test
    void pointsCarriedInsideTheOtherPoseAreChargedLessThanPointsCarriedOutside() {
        // the stretch has no counterpart in pose 2: inside the circle it may be hidden, outside it is wrong
        double[] energy = new double[2];
        for (int v = 0; v < 2; v++) {
            PointSet[] p = circleWithStretch(v == 0 ? 85 : 300);
            int[] l1 = new int[p[0].size()], l2 = new int[p[1].size()];
            java.util.Arrays.fill(l1, 1);
            java.util.Arrays.fill(l2, 1);
            GlobalRefinement.Result r = refinement(p).refine(l1, l2, new RigidTransform[] {null, RigidTransform.IDENTITY});
            assertEquals(1, r.partCount());
            energy[v] = r.energy;
        }
        assertEquals(30 * (1 - GlobalRefinement.HIDDEN), energy[1] - energy[0], 1e-6);
    }

    @Test
    void aLowerHiddenChargeTakesOffItsShareOfEveryHiddenPointAndNothingElse() {
        PointSet[] p = circleWithStretch(85);
        int[] l1 = new int[p[0].size()], l2 = new int[p[1].size()];
        java.util.Arrays.fill(l1, 1);
        java.util.Arrays.fill(l2, 1);
        RigidTransform[] start = {null, RigidTransform.IDENTITY};
        GlobalRefinement cautious = refinement(p);
        GlobalRefinement lenient = cautious.withHiddenCharge(0.5);
        GlobalRefinement.Result a = cautious.refine(l1, l2, start), b = lenient.refine(l1, l2, start);
        // the 30 stretch points are hidden inside the circle; the labelling does not depend on the charge
        assertEquals(30, a.hidden);
        assertEquals(30, b.hidden);
        assertTrue(java.util.Arrays.equals(a.labels1, b.labels1) && java.util.Arrays.equals(a.labels2, b.labels2));
        assertEquals(30 * (GlobalRefinement.HIDDEN - 0.5), a.energy - b.energy, 1e-6);
        assertEquals(b.energy, a.energyAt(0.5), 1e-9);
        assertEquals(a.energy, b.energyAt(GlobalRefinement.HIDDEN), 1e-9);
        assertEquals(0.5, lenient.hiddenCharge(), 0);
        assertEquals(GlobalRefinement.HIDDEN, cautious.hiddenCharge(), 0);
    }

    @Test
    void aChargedLabellingGivesAHiddenStretchBackToThePartThatHidesIt() {
        // pose 1: the circle (part 1) with a stretch inside it, and a bar (part 2) that moves down by
        // 300 px; the stretch starts with the bar, whose motion carries it into the open, while the
        // circle's (none) carries it inside the pose-2 circle, where it is hidden
        PointSet[] c = circleWithStretch(85);
        int nc = c[1].size(), ns = c[0].size() - nc, nb = 100;
        double[] x1 = new double[nc + ns + nb], y1 = new double[x1.length];
        double[] x2 = new double[nc + nb], y2 = new double[x2.length];
        int[] l1 = new int[x1.length], l2 = new int[x2.length];
        for (int i = 0; i < nc + ns; i++) {
            x1[i] = c[0].x(i);
            y1[i] = c[0].y(i);
            l1[i] = i < nc ? 1 : 2;
        }
        for (int i = 0; i < nc; i++) {
            x2[i] = c[1].x(i);
            y2[i] = c[1].y(i);
            l2[i] = 1;
        }
        for (int k = 0; k < nb; k++) {
            x1[nc + ns + k] = k;
            y1[nc + ns + k] = 300;
            l1[nc + ns + k] = 2;
            x2[nc + k] = k;
            y2[nc + k] = 600;
            l2[nc + k] = 2;
        }
        PointSet[] p = {new PointSet(x1, y1), new PointSet(x2, y2)};
        RigidTransform[] start = {null, RigidTransform.IDENTITY, new RigidTransform(0, 0, 300)};
        GlobalRefinement lenient = refinement(p).withHiddenCharge(0.3);
        GlobalRefinement.Result plain = lenient.refine(l1, l2, start);
        GlobalRefinement.Result charged = lenient.withChargedLabels().refine(l1, l2, start);
        int withCircle = 0, withCircleCharged = 0;
        for (int i = nc; i < nc + ns; i++) {
            withCircle += plain.labels1[i] == plain.labels1[0] ? 1 : 0;
            withCircleCharged += charged.labels1[i] == charged.labels1[0] ? 1 : 0;
        }
        // a whole point either way: the stretch stays with the bar, unexplained
        assertEquals(0, withCircle);
        assertEquals(0, plain.hidden);
        // charged as hidden, it is cheaper with the circle
        assertEquals(ns, withCircleCharged);
        assertEquals(ns, charged.hidden);
        assertEquals(2, charged.partCount());
        assertTrue(charged.energy < plain.energy, charged.energy + " against " + plain.energy);
    }

    @Test
    void aRepeatedStartGivesTheSameResultAndAChangedOneIsRefinedAfresh() {
        int[][] truth = new int[2][];
        PointSet[] p = bars(30, truth);
        RigidTransform[] motions = {null, RigidTransform.IDENTITY, RigidTransform.IDENTITY};
        int[] l1 = new int[p[0].size()], l2 = new int[p[1].size()];
        for (int i = 0; i < l1.length; i++) {
            l1[i] = p[0].x(i) < 60 ? 1 : 2; // the cut in the wrong place, both parts still
        }
        java.util.Arrays.fill(l2, 1);
        GlobalRefinement g = refinement(p);
        GlobalRefinement.Result first = g.refine(l1, l2, motions);
        assertEquals(first.energy, g.refine(l1.clone(), l2.clone(), motions.clone()).energy, 0);
        // the caller changes its own arrays afterwards: the memo must not see that
        java.util.Arrays.fill(l1, 1);
        GlobalRefinement.Result changed = g.refine(l1, l2, motions);
        GlobalRefinement.Result fresh = refinement(p).refine(l1, l2, motions);
        assertEquals(fresh.energy, changed.energy, 1e-12);
        assertTrue(java.util.Arrays.equals(fresh.labels1, changed.labels1));
    }

    @Test
    void columnsAndFitsKeptFromEarlierStartsChangeNoResult() {
        int[][] truth = new int[2][];
        PointSet[] p = bars(30, truth);
        RigidTransform turn = RigidTransform.rotationAbout(Math.toRadians(30), JOINT_X, 0);
        GlobalRefinement used = refinement(p);
        for (int cut : new int[] {60, 80, 100, 120}) {
            int[] l1 = new int[p[0].size()];
            for (int i = 0; i < l1.length; i++) {
                l1[i] = p[0].x(i) < cut ? 1 : 2;
            }
            // the same start motions every time: the refits of alike parts meet columns and fits made before
            RigidTransform[] motions = {null, RigidTransform.IDENTITY, turn};
            GlobalRefinement.Result kept = used.refine(l1, truth[1].clone(), motions);
            GlobalRefinement.Result fresh = refinement(p).refine(l1, truth[1].clone(), motions);
            assertEquals(fresh.energy, kept.energy, 0);
            assertTrue(java.util.Arrays.equals(fresh.labels1, kept.labels1));
            assertTrue(java.util.Arrays.equals(fresh.labels2, kept.labels2));
            for (int k = 1; k < fresh.motions.length; k++) {
                assertEquals(fresh.motions[k].angle(), kept.motions[k].angle(), 0);
                assertEquals(fresh.motions[k].tx(), kept.motions[k].tx(), 0);
                assertEquals(fresh.motions[k].ty(), kept.motions[k].ty(), 0);
            }
        }
    }

    /** Adds the outline of the axis-aligned box [x0, x1] x [y0, y1], every px, leaving out its top or bottom edge. */
    private static int box(double[] x, double[] y, int[] label, int n, int part, double x0, double x1, double y0,
            double y1, boolean top, boolean bottom) {
        for (double u = x0; u <= x1; u++) {
            if (top) {
                x[n] = u;
                y[n] = y0;
                label[n++] = part;
            }
            if (bottom) {
                x[n] = u;
                y[n] = y1;
                label[n++] = part;
            }
        }
        for (double v = y0 + 1; v < y1; v++) {
            x[n] = x0;
            y[n] = v;
            label[n++] = part;
            x[n] = x1;
            y[n] = v;
            label[n++] = part;
        }
        return n;
    }

    @Test
    void aLimbMatchedToItsTwinOnTheFarSideCostsAPartForItsLostJoint() {
        // a table: a 200 x 20 top and two alike 20 px legs hanging from it at x = 20 and x = 180;
        // in pose 2 each leg turns by 20 degrees about the middle of its top
        double[] x = new double[4000], y = new double[4000];
        int[] part = new int[4000];
        int n = 0;
        for (double u = 0; u <= 200; u++) {
            x[n] = u;
            y[n] = -10;
            part[n++] = 1;
            boolean underLeg = (u > 10 && u < 30) || (u > 170 && u < 190);
            if (!underLeg) {
                x[n] = u;
                y[n] = 10;
                part[n++] = 1;
            }
        }
        for (double v = -9; v < 10; v++) {
            for (double u : new double[] {0, 200}) {
                x[n] = u;
                y[n] = v;
                part[n++] = 1;
            }
        }
        n = box(x, y, part, n, 2, 10, 30, 10, 90, false, true);
        n = box(x, y, part, n, 3, 170, 190, 10, 90, false, true);
        PointSet p1 = new PointSet(java.util.Arrays.copyOf(x, n), java.util.Arrays.copyOf(y, n));
        RigidTransform turnLeft = RigidTransform.rotationAbout(Math.toRadians(20), 20, 10);
        RigidTransform turnRight = RigidTransform.rotationAbout(Math.toRadians(20), 180, 10);
        double[] x2 = new double[n], y2 = new double[n];
        for (int i = 0; i < n; i++) {
            RigidTransform m = part[i] == 1 ? RigidTransform.IDENTITY : part[i] == 2 ? turnLeft : turnRight;
            x2[i] = m.applyX(p1.x(i), p1.y(i));
            y2[i] = m.applyY(p1.x(i), p1.y(i));
        }
        PointSet p2 = new PointSet(x2, y2);
        int[] labels = java.util.Arrays.copyOf(part, n);
        double mergeCost = 5;
        GlobalRefinement g = new GlobalRefinement(p1, p2, 1.5, 2.0, 3.0, 0.5, mergeCost, 10, 10, 60);

        GlobalRefinement.Result truth = g.refine(labels, labels,
                new RigidTransform[] {null, RigidTransform.IDENTITY, turnLeft, turnRight});

        // each leg carried onto the other one: every point is explained as well as by the truth
        RigidTransform leftOntoRight = turnRight.after(new RigidTransform(0, 160, 0));
        RigidTransform rightOntoLeft = turnLeft.after(new RigidTransform(0, -160, 0));
        int[] swapped2 = labels.clone();
        for (int i = 0; i < n; i++) {
            swapped2[i] = labels[i] == 2 ? 3 : labels[i] == 3 ? 2 : labels[i];
        }
        GlobalRefinement.Result swapped = g.refine(labels, swapped2,
                new RigidTransform[] {null, RigidTransform.IDENTITY, leftOntoRight, rightOntoLeft});

        assertEquals(3, truth.partCount());
        assertEquals(3, swapped.partCount());
        assertTrue(truth.explained > 0.99 && swapped.explained > 0.99,
                "both explain the points: " + truth.explained + ", " + swapped.explained);
        // neither leg is linked to the top by a joint any more: two sets beyond the first
        assertEquals(2 * mergeCost, swapped.energy - truth.energy, 0.05 * mergeCost);
    }

    /** A discovery that found nothing used to reach the labelling with no live part (Index -1). */
    @Test
    void aStartWithoutPartsLeavesEveryPointUnassignedAndUnexplained() {
        int[][] truth = new int[2][];
        PointSet[] p = bars(30, truth);
        GlobalRefinement g = refinement(p);
        int n1 = p[0].size(), n2 = p[1].size();
        GlobalRefinement.Result none = g.refine(new int[n1], new int[n2], new RigidTransform[] {null});
        assertEquals(0, none.partCount());
        assertEquals(0, java.util.Arrays.stream(none.labels1).max().getAsInt());
        assertEquals(0, java.util.Arrays.stream(none.labels2).max().getAsInt());
        assertEquals(0, none.explained);
        assertEquals(n1 + n2, none.energy, 1e-9);

        // fused with it, a real segmentation is refined from its own labels alone
        int[] all1 = new int[n1], all2 = new int[n2];
        java.util.Arrays.fill(all1, 1);
        java.util.Arrays.fill(all2, 1);
        GlobalRefinement.Result first = g.refine(all1, all2, new RigidTransform[] {null, RigidTransform.IDENTITY});
        GlobalRefinement.Result fused = g.fuse(first, none);
        GlobalRefinement.Result again = g.refine(first.labels1, first.labels2, first.motions);
        assertTrue(first.energy < none.energy, first.energy + " against " + none.energy);
        assertEquals(again.partCount(), fused.partCount());
        assertEquals(again.energy, fused.energy, 1e-9);
        assertTrue(java.util.Arrays.equals(again.labels1, fused.labels1));
    }

    /** Parts all below the smallest size a part may have: one is kept, and every point goes to it. */
    @Test
    void whenEveryPartIsTooSmallTheLastOneLives() {
        int[][] truth = new int[2][];
        PointSet[] p = bars(30, truth);
        int n1 = p[0].size(), n2 = p[1].size();
        // a part needs more points than either pose has
        GlobalRefinement g = new GlobalRefinement(p[0], p[1], 1.5, 2.0, 3.0, 0.5, 5, n1 + 1, n2 + 1, 0);
        RigidTransform turn = RigidTransform.rotationAbout(Math.toRadians(30), JOINT_X, 0);
        GlobalRefinement.Result r = g.refine(truth[0], truth[1], new RigidTransform[] {null, RigidTransform.IDENTITY,
            turn});
        assertEquals(1, r.partCount());
        for (int l : r.labels1) {
            assertEquals(1, l);
        }
        for (int l : r.labels2) {
            assertEquals(1, l);
        }
    }
}
