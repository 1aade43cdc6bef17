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
}
