package org.rigidparts.select;

import java.util.ArrayList;
import java.util.List;
import org.rigidparts.core.Part;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;

/**
 * The energy method's energy of its own answer beside that of the true
 * labelling, on the same points and by the same energy. It tells the two
 * ways a wrong answer comes about apart: an answer cheaper than the truth
 * means the energy prefers it (the model is wrong), a dearer one means the
 * search stopped short of a cheaper state it was looking for.
 */
public final class EnergyAudit {
    /** The energy of the answer. */
    public final double found;
    /** The energy of the true labelling with the true motions, each refitted as the answer's are. */
    public final double truth;

    private EnergyAudit(double found, double truth) {
        this.found = found;
        this.truth = truth;
    }

    /**
     * @param answer the energy method's segmentation of this pair, with these options
     * @param truth1 true label of each input point of pose 1 ({@code truth2}: pose 2), 0 for none
     * @param motions the true motion of label k + 1 at index k
     */
    public static EnergyAudit of(PointSet pose1, PointSet pose2, SegmentationOptions options, Segmentation answer,
            int[] truth1, int[] truth2, List<RigidTransform> motions) {
        for (int[] labels : new int[][] {truth1, truth2}) {
            for (int l : labels) {
                if (l > motions.size()) {
                    throw new IllegalArgumentException("true label " + l + " has no motion");
                }
            }
        }
        EnergyModel model = new EnergyModel(pose1, pose2, options);
        // a pricing, not a search: no time limit applies
        MotionSelection pricing = model.selection(org.rigidparts.core.Deadline.NONE);
        int top = 0;
        for (Part p : answer.parts()) {
            top = Math.max(top, p.id());
        }
        List<RigidTransform> own = new ArrayList<>();
        for (int k = 1; k <= top; k++) {
            own.add(RigidTransform.IDENTITY);
        }
        for (Part p : answer.parts()) {
            own.set(p.id() - 1, p.transform());
        }
        double found = pricing.energyOf(onModel(model, answer.labels(1), answer.labels(2)), own);
        double truth = pricing.energyOf(onModel(model, truth1, truth2), motions);
        return new EnergyAudit(found, truth);
    }

    /** Labels of input points carried to the model's (cleaned, thinned) points, pose 1 then pose 2. */
    private static int[] onModel(EnergyModel model, int[] labels1, int[] labels2) {
        int n1 = model.pose1.size(), n2 = model.pose2.size();
        int[] out = new int[n1 + n2];
        for (int k = 0; k < n1; k++) {
            out[k] = labels1[model.prep.inputIndex(1, k)];
        }
        for (int k = 0; k < n2; k++) {
            out[n1 + k] = labels2[model.prep.inputIndex(2, k)];
        }
        return out;
    }
}
