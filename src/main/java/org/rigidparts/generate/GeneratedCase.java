package org.rigidparts.generate;

/** A drawn test case: both poses with ground truth, on one canvas. */
public final class GeneratedCase {
    private final CaseSpec spec;
    private final RenderedPose pose1;
    private final RenderedPose pose2;

    GeneratedCase(CaseSpec spec, RenderedPose pose1, RenderedPose pose2) {
        this.spec = spec;
        this.pose1 = pose1;
        this.pose2 = pose2;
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
}
