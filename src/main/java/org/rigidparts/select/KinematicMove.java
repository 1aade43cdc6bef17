package org.rigidparts.select;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.rigidparts.core.IntList;
import org.rigidparts.core.RigidTransform;

/**
 * The kinematic move of {@link MotionSelection}: the parts form a tree by
 * pose-1 contact, rooted at the largest; a part whose motion breaks its joint
 * to its parent is given, with everything beyond it, the joint rotations
 * about their contacts (Kinematics.hingedMotion); the points are labelled
 * again by expansion, and the move is kept when the whole energy, the
 * kinematic term included, falls. It is what puts two alike limbs that
 * traded places back on their own sides. The labelling that trusts the
 * pose-1 labels runs each round even with no joint broken, and is kept
 * when it alone lowers the energy.
 */
final class KinematicMove {
    private KinematicMove() {
    }

    /** Returns whether a move was kept. */
    static boolean apply(MotionSelection s, Kinematics kin) {
        int m = s.motions.size() + 1, n1 = s.data.n1;
        if (m < 3) {
            return false;
        }
        Kinematics.Contacts contacts = kin.contacts(s.labels, m);
        int[] size = new int[m];
        for (int f : s.labels) {
            size[f]++;
        }
        int root = 1;
        for (int k = 2; k < m; k++) {
            root = size[k] > size[root] ? k : root;
        }
        int[] parent = new int[m];
        Arrays.fill(parent, -1);
        List<Integer> order = new ArrayList<>();
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        parent[root] = 0;
        queue.add(root);
        while (!queue.isEmpty()) {
            int u = queue.poll();
            order.add(u);
            for (int v = 1; v < m; v++) {
                if (parent[v] < 0 && size[v] > 0 && contacts.touch(u, v)) {
                    parent[v] = u;
                    queue.add(v);
                }
            }
        }
        double energy = s.energy(s.labelling(s.columns), s.motions);
        boolean[] broken = new boolean[m];
        for (int u : order) {
            int p = parent[u];
            broken[u] = u != root && contacts.touch(p, u) && !kin.joined(Kinematics.gap(s.motions.get(p - 1),
                    s.motions.get(u - 1), contacts.x(p, u), contacts.y(p, u)));
        }
        // all broken joints in one move: two alike limbs that traded places must both go back at
        // once, since either alone leaves its new images held by the other
        List<RigidTransform> moved = new ArrayList<>(s.motions);
        boolean[] changed = new boolean[m];
        int[] labels1 = Arrays.copyOf(s.labels, n1);
        for (int v : order) {
            int pv = parent[v];
            if (v != root && (broken[v] || changed[pv]) && contacts.touch(pv, v)) {
                moved.set(v - 1, kin.hingedMotion(IntList.indicesOf(labels1, v), moved.get(pv - 1),
                        pv, v, contacts));
                changed[v] = true;
            }
        }
        // tried even when no joint is broken: the labelling that trusts pose 1 may lower the
        // energy by itself
        return !s.deadline.reached() && trial(s, moved, m, energy);
    }

    /**
     * Labels the points for the moved motions, trusting the pose-1 labels
     * first (a pose-2 point follows a motion onto that label's pose-1 points
     * only), then as every round does; keeps the result when the energy
     * falls below {@code current}, and says whether it did.
     */
    private static boolean trial(MotionSelection s, List<RigidTransform> moved, int m, double current) {
        List<double[]> first = new ArrayList<>();
        for (int k = 1; k < m; k++) {
            first.add(s.data.column(moved.get(k - 1), s.data.heldInPose1(MotionSelection.held(s.labels, k, k))));
        }
        PottsLabelling l = s.labelling(first);
        l.expandAll(MotionSelection.MAX_CYCLES, 1e-6, s.deadline);
        List<double[]> held = new ArrayList<>();
        for (int k = 1; k < m; k++) {
            held.add(s.data.column(moved.get(k - 1), s.data.heldBy(MotionSelection.held(l.label, k, k))));
        }
        PottsLabelling trial = s.labelling(held, l.label);
        trial.expandAll(MotionSelection.MAX_CYCLES, 1e-6, s.deadline);
        if (s.energy(trial, moved) >= current) {
            return false;
        }
        s.motions.clear();
        s.motions.addAll(moved);
        s.wholes.clear();
        for (RigidTransform t : moved) {
            s.wholes.add(s.data.column(t));
        }
        s.columns.clear();
        s.columns.addAll(held);
        System.arraycopy(trial.label, 0, s.labels, 0, s.labels.length);
        return true;
    }

}
