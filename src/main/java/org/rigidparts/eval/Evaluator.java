package org.rigidparts.eval;

import java.util.Arrays;
import java.util.List;
import org.rigidparts.core.IntList;
import org.rigidparts.core.Joint;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;

/**
 * Scores predicted labels against the ground truth. Points of noise (true
 * label 0) are not scored. Points near a true joint are left out too: the
 * joint disc belongs to both neighbours, so either answer is right there.
 * The band is the disc radius plus the resolution, per joint.
 */
public final class Evaluator {
    private Evaluator() {
    }

    public static Score evaluate(String name, Segmentation s, GroundTruth truth) {
        return evaluate(name, s.points(1), s.points(2), s.labels(1), s.labels(2), s.joints(), truth,
                s.resolution(), s.explained()).withOwnFlags(s.unlinkedSets(), s.stoppedAtTimeLimit());
    }

    public static Score evaluate(String name, PointSet pose1, PointSet pose2, int[] predicted1, int[] predicted2,
            List<Joint> joints, GroundTruth truth, double resolution) {
        return evaluate(name, pose1, pose2, predicted1, predicted2, joints, truth, resolution, Double.NaN);
    }

    /**
     * @param predicted1 predicted label per point of pose 1 (0 = unassigned)
     * @param joints predicted joints, may be empty
     * @param resolution the point spacing, for the joint band
     */
    /** @param explained the segmentation's explained share, NaN if not known */
    public static Score evaluate(String name, PointSet pose1, PointSet pose2, int[] predicted1, int[] predicted2,
            List<Joint> joints, GroundTruth truth, double resolution, double explained) {
        PointSet[] poses = {pose1, pose2};
        int[][] predicted = {predicted1, predicted2};
        IntList t = new IntList(), p = new IntList(), tAll = new IntList(), pAll = new IntList();
        int excluded = 0;
        int maxTrue = 0, maxPred = 0;
        boolean[] trueSeen = new boolean[1 << 16];
        boolean[] predSeen = new boolean[1 << 16];
        for (int pose = 1; pose <= 2; pose++) {
            PointSet pts = poses[pose - 1];
            if (truth.size(pose) != pts.size() || predicted[pose - 1].length != pts.size()) {
                throw new IllegalArgumentException("truth, prediction and points differ in size");
            }
            for (int i = 0; i < pts.size(); i++) {
                int tl = truth.label(pose, i);
                int pl = predicted[pose - 1][i];
                if (pl > 0) {
                    predSeen[pl] = true;
                    maxPred = Math.max(maxPred, pl);
                }
                if (tl == 0) {
                    continue;
                }
                trueSeen[tl] = true;
                maxTrue = Math.max(maxTrue, tl);
                tAll.add(tl);
                pAll.add(pl);
                if (inJointBand(truth.joints(), pose, pts.x(i), pts.y(i), resolution)) {
                    excluded++;
                    continue;
                }
                t.add(tl);
                p.add(pl);
            }
        }
        int[] ta = t.toArray(), pa = p.toArray();
        double accuracy = matchedShare(ta, pa, maxPred, maxTrue);
        double accuracyAll = matchedShare(tAll.toArray(), pAll.toArray(), maxPred, maxTrue);
        double ari = AdjustedRand.index(ta, pa);
        return new Score(name, accuracy, accuracyAll, ari, count(predSeen), count(trueSeen),
                jointError(truth.joints(), joints), ta.length, excluded, resolution, explained);
    }

    /**
     * The share of points whose predicted part is their true part after the
     * one-to-one matching of parts that agrees on most points (Hungarian);
     * NaN for no point.
     */
    private static double matchedShare(int[] truth, int[] predicted, int maxPred, int maxTrue) {
        double[][] gain = new double[maxPred + 1][maxTrue + 1];
        for (int k = 0; k < truth.length; k++) {
            if (predicted[k] > 0) {
                gain[predicted[k]][truth[k]]++;
            }
        }
        int[] assign = Hungarian.maximize(gain);
        double correct = 0;
        for (int row = 1; row < assign.length; row++) {
            if (assign[row] > 0) {
                correct += gain[row][assign[row]];
            }
        }
        return truth.length == 0 ? Double.NaN : correct / truth.length;
    }

    private static boolean inJointBand(List<TrueJoint> joints, int pose, double x, double y, double resolution) {
        for (TrueJoint j : joints) {
            double band = j.radius() + resolution;
            double dx = x - j.x(pose), dy = y - j.y(pose);
            if (dx * dx + dy * dy <= band * band) {
                return true;
            }
        }
        return false;
    }

    /** Median over both poses of the distance from each true joint to the nearest predicted joint. */
    static double jointError(List<TrueJoint> truth, List<Joint> predicted) {
        if (truth.isEmpty() || predicted.isEmpty()) {
            return Double.NaN;
        }
        double[] d = new double[2 * truth.size()];
        int k = 0;
        for (int pose = 1; pose <= 2; pose++) {
            for (TrueJoint tj : truth) {
                double best = Double.POSITIVE_INFINITY;
                for (Joint pj : predicted) {
                    best = Math.min(best, Math.hypot(pj.x(pose) - tj.x(pose), pj.y(pose) - tj.y(pose)));
                }
                d[k++] = best;
            }
        }
        Arrays.sort(d);
        return d.length % 2 == 1 ? d[d.length / 2] : 0.5 * (d[d.length / 2 - 1] + d[d.length / 2]);
    }

    private static int count(boolean[] seen) {
        int c = 0;
        for (boolean b : seen) {
            if (b) {
                c++;
            }
        }
        return c;
    }
}
