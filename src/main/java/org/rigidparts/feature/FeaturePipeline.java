package org.rigidparts.feature;

import java.util.ArrayList;
import java.util.List;
import org.rigidparts.core.GridIndex;
import org.rigidparts.core.Icp;
import org.rigidparts.core.Joint;
import org.rigidparts.core.Part;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.PreparedPair;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.core.StageTimer;
import org.rigidparts.linear.JointEstimator;

/**
 * The feature-based approach of thesis chapter 4: normals, FPFH, reciprocal
 * matching, RANSAC for the largest rigid part, then linked parts by joint
 * rotation (Algorithm 4.1).
 */
public final class FeaturePipeline {
    public static final String NAME = "feature";

    private FeaturePipeline() {
    }

    public static Segmentation run(PointSet pose1, PointSet pose2, SegmentationOptions options,
            ProgressListener progress) {
        return analyse(pose1, pose2, options, progress).segmentation();
    }

    /** The segmentation together with what the stages saw. */
    public static FeatureResult analyse(PointSet pose1, PointSet pose2, SegmentationOptions options,
            ProgressListener progress) {
        StageTimer timer = new StageTimer(progress);
        timer.begin("Removing noise", 0.0);
        PreparedPair prep = PreparedPair.prepare(pose1, pose2, options);
        double r = prep.resolution(), scale = prep.scale();
        PointSet o1 = prep.object(1), o2 = prep.object(2);

        Descriptors d1 = Descriptors.compute(o1, options, r, scale, timer, 0.05);
        Descriptors d2 = Descriptors.compute(o2, options, r, scale, timer, 0.15);
        FeatureDiagnostics diagnostics = new FeatureDiagnostics();
        IterativeSegmentation seg = new IterativeSegmentation(o1, o2, d1, d2, options, r, scale, diagnostics, timer);
        List<DetectedPart> detected = seg.run();

        timer.begin("Refining motions", 0.9);
        Icp icp = new Icp(options.icpIterations(), Math.max(1.0, r), options.matchTrim());
        List<Part> parts = new ArrayList<>();
        RigidTransform[] motions = new RigidTransform[detected.size() + 1];
        for (DetectedPart p : detected) {
            PointSet a = o1.subset(p.members1), b = o2.subset(p.members2);
            Icp.Result fit = icp.register(a, b, p.motion);
            motions[p.id] = fit.transform();
            parts.add(new Part(p.id, p.members1.length, p.members2.length, fit.transform(), fit.symmetricError()));
        }
        List<Joint> joints = joints(detected, motions, o1, o2, options.adjacencyRadius(r));
        timer.end();
        Segmentation s = new Segmentation(NAME, prep.input(1), prep.input(2), prep.inputLabels(1, seg.labels(1)),
                prep.inputLabels(2, seg.labels(2)), parts, joints, r, scale, timer.millis());
        progress.progress("Done", 1.0);
        return new FeatureResult(s, prep, diagnostics);
    }

    /**
     * Only the first stages: the reciprocal feature matches between the two
     * cleaned poses, as object-point indices of {@code prepared}. For studies of
     * the descriptors and distances (thesis 4.4.1).
     */
    public static Correspondences matches(PreparedPair prepared, SegmentationOptions options) {
        StageTimer timer = new StageTimer(ProgressListener.NONE);
        double r = prepared.resolution(), scale = prepared.scale();
        Descriptors d1 = Descriptors.compute(prepared.object(1), options, r, scale, timer, 0);
        Descriptors d2 = Descriptors.compute(prepared.object(2), options, r, scale, timer, 0);
        HistogramDistance distance = HistogramDistance.parse(options.histogramDistance());
        int[] c1 = all(prepared.object(1).size()), c2 = all(prepared.object(2).size());
        if (options.uniqueHistograms()) {
            c1 = FeatureMatcher.unique(d1.histograms, c1, d1.bins, distance);
            c2 = FeatureMatcher.unique(d2.histograms, c2, d2.bins, distance);
        }
        return FeatureMatcher.reciprocal(d1.histograms, c1, d2.histograms, c2, d1.bins, distance);
    }

    private static int[] all(int n) {
        int[] a = new int[n];
        for (int i = 0; i < n; i++) {
            a[i] = i;
        }
        return a;
    }

    /**
     * A joint for every part found through another (thesis 4.2.6), placed
     * where both final motions agree when the parts turned against each other
     * (as in the linear pipeline, thesis 3.4), else at the detection's
     * estimate. Parts found by a RANSAC restart get joints to the parts they
     * touch in both poses.
     */
    private static List<Joint> joints(List<DetectedPart> detected, RigidTransform[] motions, PointSet o1,
            PointSet o2, double adjacency) {
        List<Joint> out = new ArrayList<>();
        for (DetectedPart p : detected) {
            if (p.parent > 0) {
                out.add(place(out.size() + 1, p.parent, p.id, p.joint, motions, o1, p));
            }
        }
        for (DetectedPart p : detected) {
            if (p.parent != 0 || p.id == 1) {
                continue;
            }
            for (DetectedPart q : detected) {
                if (q.id == p.id || (q.parent == 0 && q.id > p.id)) {
                    continue;
                }
                double[] c1 = touch(o1, p.members1, q.members1, adjacency);
                double[] c2 = touch(o2, p.members2, q.members2, adjacency);
                if (c1 != null && c2 != null) {
                    out.add(place(out.size() + 1, q.id, p.id, new double[] {c1[0], c1[1], c2[0], c2[1]}, motions, o1,
                            p));
                }
            }
        }
        return out;
    }

    private static Joint place(int id, int parent, int child, double[] est, RigidTransform[] motions, PointSet o1,
            DetectedPart childPart) {
        double reach = PreparedPair.gyration(o1.subset(childPart.members1));
        double[] pivot = JointEstimator.pivot(motions[parent], motions[child], new double[] {est[0], est[1]}, reach);
        if (pivot != null) {
            return new Joint(id, parent, child, pivot[0], pivot[1], motions[child].applyX(pivot[0], pivot[1]),
                    motions[child].applyY(pivot[0], pivot[1]));
        }
        return new Joint(id, parent, child, est[0], est[1], est[2], est[3]);
    }

    private static double[] touch(PointSet o, int[] a, int[] b, double radius) {
        PointSet pb = o.subset(b);
        return ContactJoint.estimate(o.subset(a), pb, new GridIndex(pb, Math.max(1.0, radius)), radius);
    }
}
