package org.rigidparts.select;

import java.util.ArrayList;
import java.util.List;
import org.rigidparts.core.IntList;
import org.rigidparts.core.Joint;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.PreparedPair;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.linear.JointEstimator;

/**
 * The joints of a labelling: the maximum spanning tree over the parts that
 * touch in both poses, a link weighing the fewer hull edges the two parts
 * share in either pose (contact in one pose only is a pose's accident, not a
 * joint). Each link's joint lies at the fixed point of the two parts'
 * relative motion, as in thesis 3.4, when that point lies near their contact
 * and they turned against each other; else at the middle of the pose-1
 * contact, carried to pose 2 by the first part's motion.
 */
final class JointTree {
    final List<Joint> joints = new ArrayList<>();
    /** Sets of parts, beyond one, that the tree leaves apart. */
    final int unlinkedSets;

    JointTree(PointSet o1, NeighbourGraph graph, EnergySegmentation.Reading reading) {
        int parts = reading.parts.size();
        Kinematics.Contacts contacts = Kinematics.Contacts.of(graph, o1, reading.labels1, parts + 1);
        List<int[]> links = new ArrayList<>();
        for (int a = 1; a <= parts; a++) {
            for (int b = a + 1; b <= parts; b++) {
                int w = Math.min(reading.contact1[a][b], reading.contact2[a][b]);
                if (w > 0) {
                    links.add(new int[] {w, a, b});
                }
            }
        }
        links.sort((x, y) -> x[0] != y[0] ? Integer.compare(y[0], x[0])
                : x[1] != y[1] ? Integer.compare(x[1], y[1]) : Integer.compare(x[2], y[2]));
        int[] root = new int[parts + 1];
        for (int p = 0; p <= parts; p++) {
            root[p] = p;
        }
        int sets = parts;
        for (int[] link : links) {
            int a = link[1], b = link[2], ra = find(root, a), rb = find(root, b);
            if (ra == rb) {
                continue;
            }
            root[ra] = rb;
            sets--;
            joints.add(place(joints.size() + 1, a, b, o1, contacts, reading));
        }
        unlinkedSets = Math.max(0, sets - 1);
    }

    private static int find(int[] root, int p) {
        while (root[p] != p) {
            root[p] = root[root[p]];
            p = root[p];
        }
        return p;
    }

    private static Joint place(int id, int a, int b, PointSet o1, Kinematics.Contacts contacts,
            EnergySegmentation.Reading reading) {
        double[] contact = {contacts.x(a, b), contacts.y(a, b)};
        RigidTransform ta = reading.motions[a], tb = reading.motions[b];
        int small = reading.parts.get(a - 1).pointsInPose1() <= reading.parts.get(b - 1).pointsInPose1() ? a : b;
        double reach = PreparedPair.gyration(o1.subset(IntList.indicesOf(reading.labels1, small)));
        double[] pivot = JointEstimator.pivot(ta, tb, contact, reach);
        double[] at = pivot != null ? pivot : contact;
        return new Joint(id, a, b, at[0], at[1], tb.applyX(at[0], at[1]), tb.applyY(at[0], at[1]));
    }
}
