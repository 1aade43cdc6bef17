package org.rigidparts;

import org.rigidparts.feature.FeaturePipeline;
import org.rigidparts.feature.FeatureProposals;
import org.rigidparts.select.EnergySegmentation;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.linear.LinearPipeline;

/**
 * The library's entry point: segment a pose pair with a chosen method. Free
 * of ImageJ types, so scripts and other programs can call it directly.
 */
public final class RigidParts {
    private RigidParts() {
    }

    public static Segmentation segment(PointSet pose1, PointSet pose2, Method method, SegmentationOptions options,
            ProgressListener progress) {
        switch (method) {
            case LINEAR:
                return LinearPipeline.run(pose1, pose2, options, progress);
            case FEATURE:
                return FeaturePipeline.run(pose1, pose2, options, progress);
            case ENERGY:
                return EnergySegmentation.run(pose1, pose2, options, progress,
                        (o1, o2, r, scale, timer) -> new FeatureProposals(o1, o2, options, r, scale, timer));
            default:
                throw new IllegalArgumentException(method.toString());
        }
    }

    public static Segmentation segment(PointSet pose1, PointSet pose2, Method method, SegmentationOptions options) {
        return segment(pose1, pose2, method, options, ProgressListener.NONE);
    }
}
