package org.rigidparts.select;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.rigidparts.TwoBars;
import org.rigidparts.core.CurveDistance;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

class KinematicsTest {
    private static final RigidTransform TURN = RigidTransform.rotationAbout(Math.toRadians(30), TwoBars.JOINT_X, 0);

    @Test
    void aJointsGapIsSmallAtItsContactAndLargeForAPartThatMovedAway() {
        // the contact of the two bars lies across their joint, 10 px from the pivot at most
        assertEquals(0, Kinematics.gap(RigidTransform.IDENTITY, TURN, TwoBars.JOINT_X, 0), 1e-9);
        assertTrue(Kinematics.gap(RigidTransform.IDENTITY, TURN, TwoBars.JOINT_X, 10) <= 10 + 1e-9);
        RigidTransform away = new RigidTransform(Math.toRadians(30), 120, 0);
        assertTrue(Kinematics.gap(RigidTransform.IDENTITY, away, TwoBars.JOINT_X, 0) > 50);
    }

    @Test
    void theJointRotationOfTheSecondBarFindsItsTurn() {
        int[][] truth = new int[2][];
        PointSet[] p = TwoBars.make(30, truth);
        MotionEnergy data = new MotionEnergy(new CurveDistance(p[0], 3), new CurveDistance(p[1], 3), 0.5);
        Kinematics kin = new Kinematics(data, NeighbourGraph.of(p[0], p[1], 8, 2.5, 2), 10, 1);
        int[] second = org.rigidparts.core.IntList.indicesOf(truth[0], 2);
        RigidTransform t = kin.jointRotation(second, RigidTransform.IDENTITY, TwoBars.JOINT_X, 0);
        assertEquals(30, t.angleDegrees(), 0.5);
        assertEquals(0, Kinematics.gap(RigidTransform.IDENTITY, t, TwoBars.JOINT_X, 0), 1e-6);
    }

    @Test
    void aBoundedCostIsTheCostBelowItsBoundAndAtLeastTheBoundAbove() {
        int[][] truth = new int[2][];
        PointSet[] p = TwoBars.make(30, truth);
        MotionEnergy data = new MotionEnergy(new CurveDistance(p[0], 3), new CurveDistance(p[1], 3), 0.5);
        int[] second = org.rigidparts.core.IntList.indicesOf(truth[0], 2);
        MotionEnergy.Target whole = data.wholeHulls();
        double full = data.cost(RigidTransform.IDENTITY, second, whole);
        assertTrue(full > 10, "the second bar turned by 30 degrees is not where it was");
        assertEquals(full, data.costBelow(RigidTransform.IDENTITY, second, whole, full + 1), 0.0);
        double cut = data.costBelow(RigidTransform.IDENTITY, second, whole, full / 2);
        assertTrue(cut >= full / 2 && cut <= full, "stopped once at the bound: " + cut);
    }

    /**
     * A bar lying along its parent in pose 1, 2 px from it over x 100..200,
     * hinged at its left end, turned by 60 degrees in pose 2: the contact's
     * mean is mid-bar, and the turn about it misses; the hinged motion,
     * tried at the contact's ends too, finds the turn.
     */
    @Test
    void aLimbLyingAlongItsParentIsTurnedAboutTheEndOfTheirContact() {
        double[] x = new double[1400], y = new double[1400];
        int[] bar = new int[1400];
        int n = 0;
        for (int b = 1; b <= 2; b++) {
            double x0 = b == 1 ? 0 : 100, x1 = b == 1 ? 260 : 200, top = b == 1 ? -10 : 12;
            double bottom = top + (b == 1 ? 20 : 14);
            for (double u = x0; u <= x1; u++) {
                for (double v : new double[] {top, bottom}) {
                    x[n] = u;
                    y[n] = v;
                    bar[n++] = b;
                }
            }
            for (double v = top + 1; v < bottom; v++) {
                for (double u : new double[] {x0, x1}) {
                    x[n] = u;
                    y[n] = v;
                    bar[n++] = b;
                }
            }
        }
        PointSet p1 = new PointSet(java.util.Arrays.copyOf(x, n), java.util.Arrays.copyOf(y, n));
        RigidTransform hinge = RigidTransform.rotationAbout(Math.toRadians(60), 100, 12);
        double[] x2 = new double[n], y2 = new double[n];
        for (int i = 0; i < n; i++) {
            RigidTransform t = bar[i] == 1 ? RigidTransform.IDENTITY : hinge;
            x2[i] = t.applyX(p1.x(i), p1.y(i));
            y2[i] = t.applyY(p1.x(i), p1.y(i));
        }
        PointSet p2 = new PointSet(x2, y2);
        MotionEnergy data = new MotionEnergy(new CurveDistance(p1, 3), new CurveDistance(p2, 3), 0.5);
        NeighbourGraph graph = NeighbourGraph.of(p1, p2, 8, 2.5, 2);
        Kinematics kin = new Kinematics(data, graph, 10, 1);
        Kinematics.Contacts contacts = Kinematics.Contacts.of(graph, p1, bar, 3);
        assertEquals(150, contacts.x(1, 2), 2);
        int[] second = org.rigidparts.core.IntList.indicesOf(bar, 2);
        RigidTransform aboutMean = kin.jointRotation(second, RigidTransform.IDENTITY, contacts.x(1, 2),
                contacts.y(1, 2));
        RigidTransform hinged = kin.hingedMotion(second, RigidTransform.IDENTITY, 1, 2, contacts);
        assertTrue(Math.hypot(aboutMean.applyX(200, 26) - hinge.applyX(200, 26),
                aboutMean.applyY(200, 26) - hinge.applyY(200, 26)) > 5, "the turn about mid-bar lands near the hinge's");
        assertEquals(60, hinged.angleDegrees(), 0.5);
        assertEquals(0, Math.hypot(hinged.applyX(200, 26) - hinge.applyX(200, 26),
                hinged.applyY(200, 26) - hinge.applyY(200, 26)), 1);
    }
}
