package org.rigidparts.select;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.rigidparts.Method;
import org.rigidparts.RigidParts;
import org.rigidparts.TwoBars;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;

/** Two bars end to end, the second turned by 30 degrees about their joint in pose 2 (TwoBars). */
class EnergyAuditTest {
    private static final RigidTransform TURN = RigidTransform.rotationAbout(Math.toRadians(30), TwoBars.JOINT_X, 0);

    private final int[][] truth = new int[2][];
    private final PointSet[] p = TwoBars.make(30, truth);
    private final SegmentationOptions options = SegmentationOptions.defaults();

    @Test
    void aRightAnswerCostsWhatTheTruthCosts() {
        Segmentation s = RigidParts.segment(p[0], p[1], Method.ENERGY, options);
        assertEquals(2, s.parts().size(), "the method finds both bars");
        EnergyAudit audit = EnergyAudit.of(p[0], p[1], options, s, truth[0], truth[1],
                Arrays.asList(RigidTransform.IDENTITY, TURN));
        assertTrue(audit.truth > 0, "a labelling costs something: " + audit.truth);
        assertEquals(audit.truth, audit.found, 0.02 * audit.truth, "the answer is the truth, up to a few points");
    }

    @Test
    void theTruthIsCheaperThanOneMotionForBothBars() {
        EnergyModel model = new EnergyModel(p[0], p[1], options);
        MotionSelection pricing = model.selection(org.rigidparts.core.Deadline.NONE);
        int n = model.pose1.size() + model.pose2.size();
        int[] labels = new int[n], one = new int[n];
        for (int k = 0; k < model.pose1.size(); k++) {
            labels[k] = truth[0][model.prep.inputIndex(1, k)];
        }
        for (int k = 0; k < model.pose2.size(); k++) {
            labels[model.pose1.size() + k] = truth[1][model.prep.inputIndex(2, k)];
        }
        Arrays.fill(one, 1);
        double right = pricing.energyOf(labels, Arrays.asList(RigidTransform.IDENTITY, TURN));
        double merged = pricing.energyOf(one, Collections.singletonList(RigidTransform.IDENTITY));
        assertTrue(right < merged, "two motions " + right + " against one " + merged);
        // the pricing leaves the selection as it was: the same labelling prices the same twice
        assertEquals(right, pricing.energyOf(labels, Arrays.asList(RigidTransform.IDENTITY, TURN)), 1e-9);
    }

    @Test
    void aTrueLabelWithoutItsMotionIsRefused() {
        Segmentation s = RigidParts.segment(p[0], p[1], Method.ENERGY, options);
        List<RigidTransform> onlyFirst = Collections.singletonList(RigidTransform.IDENTITY);
        assertThrows(IllegalArgumentException.class, () -> EnergyAudit.of(p[0], p[1], options, s, truth[0],
                truth[1], onlyFirst));
    }
}
