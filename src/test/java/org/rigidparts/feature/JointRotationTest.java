package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

class JointRotationTest {
    /** A limb: an elongated loop from the joint at (100, 100) to the right. */
    private static PointSet limb() {
        int n = 300;
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            double t = 2 * Math.PI * i / n;
            x[i] = 170 + 60 * Math.cos(t) + 6 * Math.cos(2 * t);
            y[i] = 100 + 14 * Math.sin(t);
        }
        return new PointSet(x, y);
    }

    private static int[] all(int n) {
        int[] a = new int[n];
        for (int i = 0; i < n; i++) {
            a[i] = i;
        }
        return a;
    }

    @Test
    void thesisRotationRecoversAKnownAngleAboutAKnownPivot() {
        PointSet p = limb();
        RigidTransform truth = RigidTransform.rotationAbout(Math.toRadians(-63), 100, 100);
        PointSet q = p.transformed(truth);
        Subset dst = new Subset(q, all(q.size()), 3);
        JointRotation.Result full = new JointRotation(0.3, false).run(p, 100, 100, q, dst.index, 100, 100);
        assertEquals(-63, Math.toDegrees(full.angle), 0.1);
        // the thesis's greedy descent starts from the principal axes, which here are 63 degrees apart
        JointRotation.Result greedy = new JointRotation(0.3, true).run(p, 100, 100, q, dst.index, 100, 100);
        assertEquals(-63, Math.toDegrees(greedy.angle), 1.0);
    }

    @Test
    void pivotSearchFindsTheJointFromARoughGuess() {
        PointSet p = limb();
        // the parent moved too: the joint goes from (100, 100) to (130, 80)
        RigidTransform parent = new RigidTransform(Math.toRadians(10), 0, 0);
        parent = new RigidTransform(parent.angle(), 130 - parent.applyX(100, 100) + parent.tx(),
                80 - parent.applyY(100, 100) + parent.ty());
        RigidTransform child = LinkedPartSearch.about(100, 100, parent, Math.toRadians(48));
        PointSet q = p.transformed(child);
        Subset src = new Subset(p, all(p.size()), 3), dst = new Subset(q, all(q.size()), 3);
        // the parent's points: a short stub left of the joint
        double[] px = new double[20], py = new double[20];
        for (int i = 0; i < 20; i++) {
            px[i] = 60 + 2 * i;
            py[i] = 100;
        }
        Subset parentPoints = new Subset(new PointSet(px, py), all(20), 3);
        LinkedPartSearch.Result r = new LinkedPartSearch(1.5, 0.3)
                .run(src, dst, 108, 106, parent, parentPoints, 30, 30);
        assertEquals(48, Math.toDegrees(r.transform.angle()), 0.3);
        assertEquals(child.tx(), r.transform.tx(), 1.5);
        assertEquals(child.ty(), r.transform.ty(), 1.5);
    }
}
