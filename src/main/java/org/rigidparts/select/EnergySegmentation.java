package org.rigidparts.select;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.rigidparts.core.IntList;
import org.rigidparts.core.Part;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.PreparedPair;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.core.StageTimer;

/**
 * Segmentation by one energy over proposed motions (see MotionSelection):
 * clean and thin the pair, let a proposer suggest motions, choose among them
 * and label every point of both poses, then read parts, their motions and
 * the joints off the labelling.
 */
public final class EnergySegmentation {
    public static final String NAME = "energy";

    /** Makes the proposer for one prepared pair. */
    public interface ProposerFactory {
        MotionProposer make(PointSet object1, PointSet object2, double resolution, double scale, StageTimer timer);
    }

    /** Hull neighbours of a point in the Potts term, at most, within {@link #NEIGHBOUR_REACH} spacings. */
    static final int NEIGHBOURS = 8;
    static final double NEIGHBOUR_REACH = 2.5;
    /** Points within a limb's width (the FPFH radius) whose parts are tried as one, at most this many each. */
    static final int NEARBY = 16;
    /** Potts cost of an edge between two labels, in squared sigmas (free weight 1). */
    static final double POTTS = 2.0;
    /**
     * A motion's cost per node of a smallest part in both poses: what such a
     * part saves when its motion takes its nodes from the outlier's cost
     * (TRUNCATION^2) down to the mean cost of a point within noise (1), so
     * that a part of the smallest size just pays for itself. On the tune
     * split right pairs are flat for shares from 6 to 16 (docs/energy.md).
     */
    static final double LABEL_COST_SHARE = MotionEnergy.TRUNCATION * MotionEnergy.TRUNCATION - 1;
    /**
     * Pixel rounding in both poses alone leaves a residual of sd sqrt(2 / 12)
     * px across the curve: the floor of sigma.
     */
    static final double SIGMA_FLOOR = Math.sqrt(1.0 / 6.0);
    /**
     * Sigma per unit of the hulls' roughness (the median distance of a point
     * from the chord of its two curve neighbours, CurveDistance.roughness):
     * a median of |N(0, s)| is 0.674 s, and two poses' noise adds, so
     * sigma = sqrt(2) / 0.674 roughness.
     */
    static final double SIGMA_PER_ROUGHNESS = Math.sqrt(2.0) / 0.674;

    private EnergySegmentation() {
    }

    public static Segmentation run(PointSet pose1, PointSet pose2, SegmentationOptions options,
            ProgressListener progress, ProposerFactory proposers) {
        StageTimer timer = new StageTimer(progress, org.rigidparts.core.Deadline.in(options.timeLimitSeconds()));
        timer.begin("Removing noise", 0.0);
        EnergyModel model = new EnergyModel(pose1, pose2, options);
        PreparedPair prep = model.prep;
        PointSet o1 = model.pose1, o2 = model.pose2;
        int n1 = o1.size();
        MotionProposer proposer = proposers.make(o1, o2, model.resolution, model.scale, timer);
        timer.begin("Proposing motions", 0.3);
        List<RigidTransform> first = proposer.initial();
        MotionSelection.Result res = RestartedSelection.run(model, timer, first, asking(proposer, n1));
        refitToConvergence(model.data, res);
        timer.begin("Reading the result", 0.95);
        Reading reading = new Reading(model.data, model.graph, res);
        int[] input1 = prep.inputLabels(1, reading.labels1), input2 = prep.inputLabels(2, reading.labels2);
        List<Part> parts = reading.parts;
        if (prep.isThinned()) {
            parts = Part.recounted(parts, input1, input2);
        }
        timer.end();
        JointTree tree = new JointTree(o1, model.graph, reading);
        Segmentation s = new Segmentation(NAME, prep.input(1), prep.input(2), input1, input2, parts, tree.joints,
                prep.inputResolution(), model.scale, timer.millis(), reading.explained, tree.unlinkedSets)
                .stoppedAtTimeLimit(timer.deadline().reached());
        progress.progress("Done", 1.0);
        return s;
    }

    /**
     * Refits each part's motion to its own nodes until their cost stops
     * falling (at most {@link #FINAL_REFITS} times): the selection's rounds
     * refit a few times each, enough to choose labels but not to place a
     * joint, which sits at the fixed point of two motions and moves with
     * their error. The labels stay as they are. On the tune split the median
     * joint error of right pairs fell from 0.61 to 0.55 resolutions.
     */
    static void refitToConvergence(MotionEnergy data, MotionSelection.Result res) {
        for (int k = 1; k < res.motions.length; k++) {
            int[] member = IntList.indicesOf(res.labels, k);
            if (member.length < 2) {
                continue;
            }
            MotionEnergy.Target target = data.heldBy(MotionSelection.held(res.labels, k, k));
            RigidTransform t = res.motions[k];
            double cost = data.cost(t, member, target);
            for (int r = 0; r < FINAL_REFITS; r++) {
                RigidTransform next = data.refit(member, t, target);
                double c = data.cost(next, member, target);
                if (!(c < cost)) {
                    break;
                }
                t = next;
                cost = c;
            }
            res.motions[k] = t;
        }
    }

    /** A bound on the final refits of one motion, which converge long before it. */
    static final int FINAL_REFITS = 20;

    /** The selection's way to ask the proposer: its flags of unexplained nodes split by pose. */
    static MotionSelection.Proposer asking(MotionProposer proposer, int n1) {
        return open -> proposer.more(Arrays.copyOfRange(open, 0, n1), Arrays.copyOfRange(open, n1, open.length));
    }

    /** Parts numbered by size, largest first, with their motions, residuals and contacts. */
    static final class Reading {
        final int[] labels1;
        final int[] labels2;
        final List<Part> parts = new ArrayList<>();
        final RigidTransform[] motions;
        final double explained;
        /** Per pair of parts, how many Potts edges join them in pose 1 and in pose 2. */
        final int[][] contact1;
        final int[][] contact2;

        Reading(MotionEnergy data, NeighbourGraph graph, MotionSelection.Result res) {
            int n1 = data.n1, k = res.motions.length;
            int[] size = new int[k];
            for (int f : res.labels) {
                size[f]++;
            }
            Integer[] order = new Integer[k - 1];
            for (int m = 1; m < k; m++) {
                order[m - 1] = m;
            }
            Arrays.sort(order, (a, b) -> size[b] != size[a] ? Integer.compare(size[b], size[a])
                    : Integer.compare(a, b));
            int[] renumber = new int[k];
            int parts = 0;
            motions = new RigidTransform[k];
            motions[0] = RigidTransform.IDENTITY;
            for (int m : order) {
                if (size[m] > 0) {
                    renumber[m] = ++parts;
                    motions[parts] = res.motions[m];
                }
            }
            labels1 = new int[n1];
            labels2 = new int[data.n2];
            for (int i = 0; i < res.labels.length; i++) {
                int f = renumber[res.labels[i]];
                if (i < n1) {
                    labels1[i] = f;
                } else {
                    labels2[i - n1] = f;
                }
            }
            int explainedNodes = 0;
            double sigma = data.sigma(), top = data.outlierCost();
            for (int p = 1; p <= parts; p++) {
                double[] c = data.column(motions[p]);
                double sum = 0;
                int count1 = 0, count2 = 0, within = 0;
                for (int i = 0; i < c.length; i++) {
                    int f = i < n1 ? labels1[i] : labels2[i - n1];
                    if (f != p) {
                        continue;
                    }
                    if (i < n1) {
                        count1++;
                    } else {
                        count2++;
                    }
                    if (c[i] < top) {
                        within++;
                        sum += c[i];
                    }
                }
                explainedNodes += within;
                double rms = within > 0 ? sigma * Math.sqrt(sum / within) : Double.NaN;
                this.parts.add(new Part(p, count1, count2, motions[p], rms));
            }
            explained = res.labels.length == 0 ? 0 : explainedNodes / (double) res.labels.length;
            contact1 = new int[parts + 1][parts + 1];
            contact2 = new int[parts + 1][parts + 1];
            for (int e = 0; e < graph.edges; e++) {
                int a = graph.a[e], b = graph.b[e];
                int fa = a < n1 ? labels1[a] : labels2[a - n1], fb = b < n1 ? labels1[b] : labels2[b - n1];
                if (fa > 0 && fb > 0 && fa != fb) {
                    int[][] c = a < n1 ? contact1 : contact2;
                    c[fa][fb]++;
                    c[fb][fa]++;
                }
            }
        }
    }
}
