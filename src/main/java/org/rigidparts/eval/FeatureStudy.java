package org.rigidparts.eval;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.PreparedPair;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.feature.Correspondences;
import org.rigidparts.feature.FeaturePipeline;

/**
 * The parameter study of the feature method: the thesis's parameter sets of
 * Table 4.1 against our defaults, and the share of right correspondences for
 * each histogram distance (4.4.1), layout and normal orientation.
 */
public final class FeatureStudy {
    /** One row of thesis Table 4.1: FN, NN, tau RANSAC, tau JR, W, DC. */
    public static final class ThesisRow {
        public final int iteration;
        final int fn;
        final int nn;
        final double tauRansac;
        final double tauJoint;
        final double w;
        final String distance;

        ThesisRow(int iteration, int fn, int nn, double tauRansac, double tauJoint, double w, String distance) {
            this.iteration = iteration;
            this.fn = fn;
            this.nn = nn;
            this.tauRansac = tauRansac;
            this.tauJoint = tauJoint;
            this.w = w;
            this.distance = distance;
        }

        /** The thesis's own choices with this row's hand-tuned values. */
        public SegmentationOptions options() {
            return SegmentationOptions.defaults().thesisFeatureChoices().featureNeighbours(fn).normalNeighbours(nn)
                    .ransacOverlap(tauRansac).jointOverlap(tauJoint).minJointWeight(w).histogramDistance(distance)
                    .ransacMaxIterations(distance.equals("KL") ? 100 : 250).build(); // thesis 4.4.1
        }

        public String describe() {
            return String.format(Locale.ROOT, "FN %d, NN %d, tau %.1f / %.1f, W %.1f, %s", fn, nn, tauRansac,
                    tauJoint, w, distance);
        }
    }

    /** Thesis Table 4.1, iterations 1 to 6. */
    public static List<ThesisRow> thesisTable() {
        List<ThesisRow> rows = new ArrayList<>();
        rows.add(new ThesisRow(1, 6, 2, 3.0, 6.0, 0.5, "L2"));
        rows.add(new ThesisRow(2, 6, 2, 3.0, 7.0, 0.5, "L2"));
        rows.add(new ThesisRow(3, 6, 2, 3.0, 6.0, 0.3, "L2"));
        rows.add(new ThesisRow(4, 4, 2, 3.0, 6.0, 0.3, "L2"));
        rows.add(new ThesisRow(5, 10, 2, 3.0, 7.0, 0.3, "chi2"));
        rows.add(new ThesisRow(6, 6, 2, 3.0, 6.0, 0.3, "KL"));
        return rows;
    }

    private FeatureStudy() {
    }

    /** Correspondences found, and how many join the same true part at the right place (within 2 r). */
    public static int[] correspondences(PointSet pose1, PointSet pose2, GroundTruth truth, SegmentationOptions o) {
        PreparedPair prep = PreparedPair.prepare(pose1, pose2, o);
        Correspondences cs = FeaturePipeline.matches(prep, o);
        if (truth == null) {
            return new int[] {cs.size(), -1};
        }
        int[] l1 = new int[pose1.size()], l2 = new int[pose2.size()];
        for (int i = 0; i < l1.length; i++) {
            l1[i] = truth.label(1, i);
        }
        for (int i = 0; i < l2.length; i++) {
            l2[i] = truth.label(2, i);
        }
        double r = prep.resolution();
        TruthMotions motions = TruthMotions.fit(pose1, l1, pose2, l2);
        int right = 0;
        for (int k = 0; k < cs.size(); k++) {
            int a = prep.inputIndex(1, cs.source(k)), b = prep.inputIndex(2, cs.target(k));
            RigidTransform t = l1[a] == l2[b] ? motions.of(l1[a]) : null;
            if (t != null) {
                double dx = t.applyX(pose1.x(a), pose1.y(a)) - pose2.x(b);
                double dy = t.applyY(pose1.x(a), pose1.y(a)) - pose2.y(b);
                right += dx * dx + dy * dy <= 4 * r * r ? 1 : 0;
            }
        }
        return new int[] {cs.size(), right};
    }

    /** Parts and joints found, and the score where there is ground truth. */
    public static String run(String name, PointSet pose1, PointSet pose2, GroundTruth truth, SegmentationOptions o) {
        Segmentation s = FeaturePipeline.run(pose1, pose2, o, org.rigidparts.core.ProgressListener.NONE);
        if (truth == null) {
            return String.format(Locale.ROOT, "%d parts, %d joints", s.parts().size(), s.joints().size());
        }
        Score sc = Evaluator.evaluate(name, s, truth);
        return String.format(Locale.ROOT, "%d / %d parts, %.2f", sc.predictedParts(), sc.trueParts(), sc.accuracy());
    }
}
