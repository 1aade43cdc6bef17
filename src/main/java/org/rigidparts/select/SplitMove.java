package org.rigidparts.select;

import java.util.ArrayList;
import java.util.List;
import org.rigidparts.core.RigidTransform;

/**
 * The counterpart of {@link MergeMove}: a label that holds pieces a limb
 * apart (see {@link Pieces}) pays for each, so each of its smaller pose-1
 * pieces is tried as a part of its own, its motion refitted to it from the
 * label's, its label let spread by one expansion (which brings its pose-2
 * nodes along), and kept when the energy, each label priced against what it
 * holds, falls.
 */
final class SplitMove {
    private SplitMove() {
    }

    /** Tries the splits of every label with more than one piece; returns whether one was kept. */
    static boolean all(MotionSelection s) {
        if (s.pieces == null) {
            return false;
        }
        boolean any = false;
        int labels = s.motions.size() + 1;
        double energy = Double.NaN;
        for (int f = 1; f < labels && s.motions.size() < MotionSelection.MAX_MOTIONS; f++) {
            // most labels are one piece in pose 1, which settles it without counting pose 2
            int[][] pieces = s.pieces.pose1Pieces(s.labels, f);
            if (pieces.length < 2 || s.pieces.extraOf(s.labels, f) == 0) {
                continue;
            }
            for (int q = 1; q < pieces.length && s.motions.size() < MotionSelection.MAX_MOTIONS; q++) {
                if (Double.isNaN(energy)) {
                    energy = s.restrictedEnergy(s.labels);
                }
                double after = split(s, f, pieces[q], energy);
                any |= after < energy;
                energy = Math.min(after, energy);
            }
        }
        return any;
    }

    /** The energy after the split when it is kept, else {@code before}. */
    private static double split(MotionSelection s, int f, int[] piece, double before) {
        RigidTransform t = s.data.refit(piece, s.motions.get(f - 1), s.data.wholeHulls());
        double[] column = s.data.column(t);
        List<double[]> costs = new ArrayList<>(s.wholes);
        costs.add(column);
        int alpha = costs.size();
        int[] start = s.labels.clone();
        for (int i : piece) {
            start[i] = alpha;
        }
        PottsLabelling l = s.labelling(costs, start);
        l.expand(alpha);
        List<RigidTransform> with = new ArrayList<>(s.motions);
        with.add(t);
        double after = s.restrictedEnergy(l.label, with, costs);
        if (!(after < before)) {
            return before;
        }
        s.motions.add(t);
        s.columns.add(column);
        s.wholes.add(column);
        s.labels = l.label;
        return after;
    }
}
