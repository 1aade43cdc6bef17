package org.rigidparts.generate;

import java.util.ArrayList;
import java.util.List;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.eval.GroundTruth;
import org.rigidparts.eval.TrueJoint;

/** A drawn test case: both poses with ground truth, on one canvas. */
public final class GeneratedCase {
    private final CaseSpec spec;
    private final RenderedPose pose1;
    private final RenderedPose pose2;
    /** The poses as drawn, on this case's canvas. */
    private final Pose placed1;
    private final Pose placed2;

    GeneratedCase(CaseSpec spec, RenderedPose pose1, RenderedPose pose2, Pose placed1, Pose placed2) {
        this.spec = spec;
        this.pose1 = pose1;
        this.pose2 = pose2;
        this.placed1 = placed1;
        this.placed2 = placed2;
    }

    public CaseSpec spec() {
        return spec;
    }

    public RenderedPose pose(int pose) {
        return pose == 1 ? pose1 : pose2;
    }

    public int width() {
        return pose1.width();
    }

    public int height() {
        return pose1.height();
    }

    /** The true part of every point of both poses, and the true joints. */
    public GroundTruth truth() {
        int[][] t = new int[2][];
        for (int pose = 1; pose <= 2; pose++) {
            RenderedPose r = pose(pose);
            t[pose - 1] = new int[r.size()];
            for (int i = 0; i < r.size(); i++) {
                t[pose - 1][i] = r.truth(i) == 0 ? 0 : spec.trueLabel(r.truth(i) - 1);
            }
        }
        return new GroundTruth(t[0], t[1], trueJoints(), trueMotions());
    }

    /**
     * The exact motion, pose 1 to pose 2, of each true part (index: its
     * label; 0 unused): the frame of one of its model parts in pose 2 after
     * the inverse of that frame in pose 1.
     */
    public RigidTransform[] trueMotions() {
        return placed1.motionsTo(placed2, spec.model, spec::trueLabel);
    }

    /**
     * The true joints: each links a child part to its parent, by their true
     * labels; a joint inside one true part (one that did not move) is none.
     */
    public List<TrueJoint> trueJoints() {
        double[][] j1 = pose1.joints(), j2 = pose2.joints();
        List<TrueJoint> out = new ArrayList<>();
        for (int k = 0; k < j1.length; k++) {
            int child = (int) j1[k][3];
            int a = spec.trueLabel(spec.model().parts().get(child - 1).parent()), b = spec.trueLabel(child - 1);
            if (a != b) {
                out.add(new TrueJoint(a, b, j1[k][0], j1[k][1], j2[k][0], j2[k][1], j1[k][2]));
            }
        }
        return out;
    }
}
