package org.rigidparts.select;

import java.util.Arrays;

/** The drop move of {@link MotionSelection}: motions that do not pay their cost leave. */
final class DropMove {
    private DropMove() {
    }

    /**
     * Drops each motion with fewer than the fewest points of a part in
     * either pose, and then, smallest first, each whose drop lowers the
     * energy: its nodes take their best other label, node by node against
     * the neighbours' labels at the time, and the energy is measured with
     * every label's costs restricted to the points it then holds.
     */
    static void unpaid(MotionSelection s) {
        int m = s.motions.size() + 1;
        // the dropped nodes choose among the other labels against the whole hulls, as merges do:
        // when two alike parts trade halves, no label holds their images until the next restriction
        PottsLabelling l = s.labelling(s.wholes);
        int[] sizes = new int[m], sizes1 = new int[m];
        for (int i = 0; i < s.labels.length; i++) {
            sizes[s.labels[i]]++;
            sizes1[s.labels[i]] += i < s.data.n1 ? 1 : 0;
        }
        Integer[] order = new Integer[m - 1];
        for (int k = 1; k < m; k++) {
            order[k - 1] = k;
        }
        Arrays.sort(order, (x, y) -> Integer.compare(sizes[x], sizes[y]));
        double kept = Double.NaN;
        for (int k : order) {
            if (sizes[k] == 0) {
                continue;
            }
            // a part must be seen in both poses with the points a part needs at least
            boolean tooSmall = sizes1[k] < s.minPart1 || sizes[k] - sizes1[k] < s.minPart2;
            int[] before = l.label.clone();
            for (int i = 0; i < l.nodes; i++) {
                if (l.label[i] != k) {
                    continue;
                }
                l.label[i] = l.cheapestOtherThan(i, k);
            }
            if (tooSmall) {
                kept = Double.NaN;
                continue;
            }
            // the node-by-node move is judged by the energy itself, each label's costs measured
            // against the points it holds after the move (whole-hull costs alone let a dropped
            // leg's points go to any motion that lays them near some outline)
            if (Double.isNaN(kept)) {
                kept = s.restrictedEnergy(before);
            }
            double after = s.restrictedEnergy(l.label);
            if (after < kept) {
                kept = after;
            } else {
                System.arraycopy(before, 0, l.label, 0, l.nodes);
            }
        }
        s.labels = l.label;
        s.restrict();
    }
}
