package org.rigidparts.select;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.rigidparts.TwoBars;
import org.rigidparts.core.CurveDistance;
import org.rigidparts.core.Deadline;
import org.rigidparts.core.IntList;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

/**
 * Two bars end to end (TwoBars), the second turned by 40 degrees about their
 * joint; the first bar is labelled with its motion and the second is left
 * unexplained: a joint proposal must carry the second onto its pose-2 place.
 */
class JointProposalsTest {
    @Test
    void anUnexplainedLimbIsProposedTurnedAboutWhereItTouchesItsParent() {
        int[][] truth = new int[2][];
        PointSet[] p = TwoBars.make(40, truth);
        MotionEnergy data = new MotionEnergy(new CurveDistance(p[0], 3), new CurveDistance(p[1], 3), 0.5);
        NeighbourGraph graph = NeighbourGraph.of(p[0], p[1], 8, 2.5, 2);
        NeighbourGraph nearby = NeighbourGraph.of(p[0], p[1], 16, 6, 1);
        int n1 = data.n1;
        Kinematics kinematics = new Kinematics(data, graph, 10, 1);
        MotionSelection s = new MotionSelection(data, graph, nearby, 1, 5, 5, Deadline.NONE, kinematics, null);
        s.motions.add(RigidTransform.IDENTITY);
        s.labels = new int[data.nodes()];
        boolean[] open = new boolean[data.nodes()];
        int[] second = IntList.indicesOf(truth[0], 2);
        for (int i = 0; i < data.nodes(); i++) {
            boolean onSecond = i < n1 ? truth[0][i] == 2 : truth[1][i - n1] == 2;
            s.labels[i] = onSecond ? 0 : 1;
            open[i] = onSecond;
        }
        List<RigidTransform> proposals = JointProposals.propose(s, kinematics, open, 5);
        double best = Double.POSITIVE_INFINITY;
        for (RigidTransform t : proposals) {
            best = Math.min(best, data.cost(t, second, data.wholeHulls()) / second.length);
        }
        // within noise: under a squared sigma a point, where the outlier costs 9
        assertTrue(best < 1, "the best proposal leaves the second bar at " + best + " squared sigmas a point");
        assertTrue(proposals.size() <= 4, proposals.size() + " proposals for one open piece");
    }
}
