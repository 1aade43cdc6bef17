package org.rigidparts.eval;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Arrays;
import java.util.Collections;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.Joint;
import org.rigidparts.core.PointSet;

class EvaluatorTest {
    private static PointSet line(int n) {
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = 10 * i;
        }
        return new PointSet(x, y);
    }

    @Test
    void renamedPartsAreRightAndJointBandIsExcluded() {
        PointSet p = line(10);
        int[] truth = {1, 1, 1, 1, 1, 2, 2, 2, 2, 2};
        int[] pred = {7, 7, 7, 7, 3, 3, 3, 3, 3, 0};
        // joint between x=40 and x=50, radius 3: with resolution 10 the band reaches 13 px
        TrueJoint j = new TrueJoint(1, 2, 45, 0, 45, 0, 3);
        GroundTruth gt = new GroundTruth(truth, truth, Arrays.asList(j));
        Score s = Evaluator.evaluate("line", p, p, pred, pred, Arrays.asList(new Joint(1, 3, 7, 48, 4, 45, 0)), gt, 10);
        assertEquals(16, s.scoredPoints());
        assertEquals(4, s.excludedPoints());
        // points 0-3 right (7 -> 1), 6-8 right (3 -> 2), 9 unassigned: 7 of 8 per pose
        assertEquals(7.0 / 8, s.accuracy(), 1e-12);
        assertEquals(2, s.predictedParts());
        assertEquals(2, s.trueParts());
        assertEquals(2.5, s.jointError(), 1e-12); // median of 5 and 0
    }

    @Test
    void noPredictedJointsGiveNoJointError() {
        PointSet p = line(4);
        int[] t = {1, 1, 2, 2};
        GroundTruth gt = new GroundTruth(t, t, Arrays.asList(new TrueJoint(1, 2, 15, 0, 15, 0, 1)));
        Score s = Evaluator.evaluate("x", p, p, t, t, Collections.<Joint>emptyList(), gt, 1);
        assertEquals(1.0, s.accuracy(), 1e-12);
        assertEquals(Double.NaN, s.jointError());
    }
}
