package org.rigidparts.linear;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.Joint;
import org.rigidparts.core.PointSet;

class JointEstimatorTest {
    /** Points 1 px apart along y = 0, and labels that cut them into parts of {@code partSize} points. */
    private static PointSet line(int n, double gapAfterEachPart, int partSize) {
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = i + gapAfterEachPart * (i / partSize);
        }
        return new PointSet(x, y);
    }

    private static int[] labels(int n, int partSize) {
        int[] l = new int[n];
        for (int i = 0; i < n; i++) {
            l[i] = i / partSize + 1;
        }
        return l;
    }

    @Test
    void aLongChainHasAJointBetweenEachPairOfNeighboursAtTheirContact() {
        // 60 parts, more label pairs than the contact table starts with: it has to grow
        int parts = 60, size = 5, n = parts * size;
        PointSet pose = line(n, 0, size);
        int[] l = labels(n, size);
        List<Joint> joints = new JointEstimator(4, 1.5).estimate(pose, l, pose, l, parts);
        assertEquals(parts - 1, joints.size());
        for (int k = 0; k < joints.size(); k++) {
            Joint j = joints.get(k);
            assertEquals(k + 1, j.partA());
            assertEquals(k + 2, j.partB());
            // the one pair within 1.5 px: the last point of a part and the first of the next
            assertEquals(size * (k + 1) - 0.5, j.x1(), 1e-12);
            assertEquals(0, j.y1(), 1e-12);
        }
    }

    @Test
    void partsThatTouchInOnePoseOnlyHaveNoJoint() {
        int parts = 40, size = 5, n = parts * size;
        int[] l = labels(n, size);
        PointSet touching = line(n, 0, size);
        PointSet apart = line(n, 3, size);
        assertEquals(0, new JointEstimator(4, 1.5).estimate(touching, l, apart, l, parts).size());
        assertEquals(0, new JointEstimator(4, 1.5).estimate(apart, l, touching, l, parts).size());
    }
}
