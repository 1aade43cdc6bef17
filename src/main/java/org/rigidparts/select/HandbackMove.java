package org.rigidparts.select;

/**
 * The other way out for a label's stray piece (see {@link SplitMove}): each
 * smaller pose-1 piece of a label hands its nodes to their best other label,
 * node by node against the neighbours' labels, and the move is kept when
 * the whole energy falls. The expansions do not see the kinematic term, so a
 * label may take a piece where it touches parts it is not joined to; the
 * broken joints this makes cost more than the piece saves.
 */
final class HandbackMove {
    private HandbackMove() {
    }

    /** Tries every label's smaller pieces; returns whether one was handed back. */
    static boolean all(MotionSelection s) {
        if (s.pieces == null) {
            return false;
        }
        boolean any = false;
        int m = s.motions.size() + 1;
        double energy = Double.NaN;
        // the handed nodes choose against the whole hulls, as dropped ones do
        PottsLabelling l = s.labelling(s.wholes);
        for (int f = 1; f < m; f++) {
            int[][] pieces = s.pieces.pose1Pieces(l.label, f);
            for (int q = 1; q < pieces.length; q++) {
                if (Double.isNaN(energy)) {
                    energy = s.restrictedEnergy(l.label);
                }
                int[] before = l.label.clone();
                for (int i : pieces[q]) {
                    l.label[i] = l.cheapestOtherThan(i, f);
                }
                double after = s.restrictedEnergy(l.label);
                if (after < energy) {
                    energy = after;
                    any = true;
                } else {
                    System.arraycopy(before, 0, l.label, 0, l.nodes);
                }
            }
        }
        if (any) {
            s.labels = l.label;
            s.restrict();
        }
        return any;
    }
}
