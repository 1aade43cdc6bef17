package org.rigidparts.select;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.CurveDistance;
import org.rigidparts.core.Deadline;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.TwoBars;

/**
 * Two bars end to end, outlined every px; in pose 2 the second turns by 30
 * degrees about their joint (TwoBars).
 */
class MotionSelectionTest {
    private static final RigidTransform TURN = RigidTransform.rotationAbout(Math.toRadians(30),
            TwoBars.JOINT_X, 0);

    private static MotionSelection.Result select(PointSet[] p, List<RigidTransform> proposals) {
        MotionEnergy data = new MotionEnergy(new CurveDistance(p[0], 3), new CurveDistance(p[1], 3), 0.5);
        NeighbourGraph graph = NeighbourGraph.of(p[0], p[1], 8, 2.5, 2);
        NeighbourGraph nearby = NeighbourGraph.of(p[0], p[1], 16, 6, 1);
        int n = data.nodes();
        return new MotionSelection(data, graph, nearby, 0.02 * n, (int) (0.01 * n), (int) (0.01 * n), Deadline.NONE, null, null).run(proposals,
                null);
    }

    /** The share of nodes whose label is the one most of their true part's nodes got. */
    private static double agreement(int[][] truth, MotionSelection.Result r) {
        int[] all = new int[truth[0].length + truth[1].length];
        System.arraycopy(truth[0], 0, all, 0, truth[0].length);
        System.arraycopy(truth[1], 0, all, truth[0].length, truth[1].length);
        int right = 0;
        for (int part = 1; part <= 2; part++) {
            int[] votes = new int[r.motions.length];
            for (int i = 0; i < all.length; i++) {
                if (all[i] == part) {
                    votes[r.labels[i]]++;
                }
            }
            right += Arrays.stream(votes).max().getAsInt();
        }
        return right / (double) all.length;
    }

    @Test
    void theTrueMotionsAreChosenAmongWrongOnesAndLabelTheirBars() {
        int[][] truth = new int[2][];
        PointSet[] p = TwoBars.make(30, truth);
        RigidTransform wrong = RigidTransform.rotationAbout(Math.toRadians(-30), TwoBars.JOINT_X, 0);
        MotionSelection.Result r = select(p, Arrays.asList(wrong, RigidTransform.IDENTITY, TURN));
        assertEquals(3, r.motions.length, "the outlier label and two motions");
        assertTrue(agreement(truth, r) >= 0.98, "agreement " + agreement(truth, r));
    }

    /**
     * A bar's straight edges slide along themselves: a motion that shifts the
     * first bar by 2 px along its length explains most of its outline as
     * well as the true one. The label cost, with the merge's refit, must
     * keep one motion per bar.
     */
    @Test
    void aMotionThatSlidesAlongAStraightEdgeIsMergedIntoItsPart() {
        int[][] truth = new int[2][];
        PointSet[] p = TwoBars.make(30, truth);
        RigidTransform slid = new RigidTransform(0, 2, 0), tilted = new RigidTransform(Math.toRadians(0.5), 1, 0);
        MotionSelection.Result r = select(p, Arrays.asList(slid, tilted, RigidTransform.IDENTITY, TURN));
        assertEquals(3, r.motions.length, "the outlier label and two motions");
        assertTrue(agreement(truth, r) >= 0.98, "agreement " + agreement(truth, r));
    }

    @Test
    void withOnlyTheSlidMotionItsRefitRecoversTheFirstBar() {
        int[][] truth = new int[2][];
        PointSet[] p = TwoBars.make(30, truth);
        MotionSelection.Result r = select(p, Arrays.asList(new RigidTransform(0, 2, 0), TURN));
        assertEquals(3, r.motions.length);
        RigidTransform first = r.labels[0] == 1 ? r.motions[1] : r.motions[2];
        assertEquals(0, first.tx(), 0.2);
        assertEquals(0, first.angleDegrees(), 0.1);
    }
}
