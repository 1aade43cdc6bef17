package org.rigidparts.select;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.rigidparts.core.IntList;
import org.rigidparts.core.RigidTransform;

/**
 * Proposals of joint rotations (thesis 4.2.6) for the pieces of pose 1 that
 * no chosen motion explains within 2 sigma (MotionSelection.unexplained):
 * each such connected piece is taken as a limb hinged to the part it
 * touches most, turned about where the two touch, and refitted to the
 * piece. A small limb offers too few descriptor matches for
 * RANSAC to find its motion, but its hinge is in plain sight.
 */
final class JointProposals {
    private JointProposals() {
    }

    static List<RigidTransform> propose(MotionSelection s, Kinematics kinematics, boolean[] open, int minPiece) {
        List<RigidTransform> out = new ArrayList<>();
        NeighbourGraph g = s.graph;
        int n1 = s.data.n1, m = s.motions.size() + 1;
        int[] piece = new int[n1];
        Arrays.fill(piece, -1);
        int[] stack = new int[n1];
        IntList members = new IntList();
        int pieces = 0;
        for (int seed = 0; seed < n1; seed++) {
            if (!open[seed] || piece[seed] >= 0) {
                continue;
            }
            members.clear();
            int top = 0;
            stack[top++] = seed;
            piece[seed] = pieces;
            int[] touch = new int[m];
            double[] sx = new double[m], sy = new double[m];
            while (top > 0) {
                int i = stack[--top];
                members.add(i);
                for (int e = g.start[i]; e < g.start[i + 1]; e++) {
                    int j = g.other[e];
                    if (j >= n1) {
                        continue;
                    }
                    if (open[j]) {
                        if (piece[j] < 0) {
                            piece[j] = pieces;
                            stack[top++] = j;
                        }
                    } else if (s.labels[j] > 0) {
                        int f = s.labels[j];
                        touch[f]++;
                        sx[f] += s.data.pose1.x(j);
                        sy[f] += s.data.pose1.y(j);
                    }
                }
            }
            pieces++;
            if (members.size() < minPiece) {
                continue;
            }
            int parent = 0;
            for (int f = 1; f < m; f++) {
                if (touch[f] > touch[parent]) {
                    parent = f;
                }
            }
            if (parent == 0) {
                continue;
            }
            int[] nodes = members.toArray();
            RigidTransform turned = kinematics.jointRotation(nodes, s.motions.get(parent - 1),
                    sx[parent] / touch[parent], sy[parent] / touch[parent]);
            out.add(turned);
            out.add(s.data.refit(nodes, turned, s.data.wholeHulls()));
        }
        return out;
    }
}
