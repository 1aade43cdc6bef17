package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

class LrpRansacTest {
    @Test
    void recoversAKnownRigidMotionAtSeventyPercentOutliers() {
        PointSet p = Shapes.blob(600);
        RigidTransform truth = new RigidTransform(Math.toRadians(41), -35, 120);
        PointSet q = Shapes.moved(p, truth);
        Random r = new Random(9);
        int m = 200;
        int[] s = new int[m], t = new int[m];
        for (int k = 0; k < m; k++) {
            s[k] = r.nextInt(p.size());
            // 30 % right, 70 % wrong
            t[k] = k < 60 ? s[k] : (s[k] + 50 + r.nextInt(p.size() - 100)) % p.size();
        }
        int[] all = new int[p.size()];
        for (int i = 0; i < all.length; i++) {
            all[i] = i;
        }
        Subset src = new Subset(p, all, 4), dst = new Subset(q, all, 4);
        LrpRansac ransac = new LrpRansac(2, 4, 20, 0.999, 2000, 1.5, 10, 10);
        LrpRansac.Result res = ransac.run(src, dst, new Correspondences(s, t), new Random(1));
        assertNotNull(res);
        assertEquals(41, res.transform.angleDegrees(), 0.2);
        assertEquals(-35, res.transform.tx(), 1.0);
        assertEquals(120, res.transform.ty(), 1.0);
        assertTrue(res.overlap.cluster1.length > 0.95 * p.size());
        assertTrue(res.inliers.length >= 60);
    }

    @Test
    void sameSeedSameAnswer() {
        PointSet p = Shapes.blob(300);
        PointSet q = Shapes.moved(p, new RigidTransform(0.3, 5, 5));
        Random r = new Random(4);
        int[] s = new int[80], t = new int[80];
        for (int k = 0; k < 80; k++) {
            s[k] = r.nextInt(300);
            t[k] = k % 3 == 0 ? s[k] : r.nextInt(300);
        }
        int[] all = new int[300];
        for (int i = 0; i < 300; i++) {
            all[i] = i;
        }
        Correspondences cs = new Correspondences(s, t);
        LrpRansac ransac = new LrpRansac(2, 4, 20, 0.99, 500, 1.5, 10, 10);
        LrpRansac.Result a = ransac.run(new Subset(p, all, 4), new Subset(q, all, 4), cs, new Random(7));
        LrpRansac.Result b = ransac.run(new Subset(p, all, 4), new Subset(q, all, 4), cs, new Random(7));
        assertEquals(a.transform.angle(), b.transform.angle(), 0);
        assertEquals(a.transform.tx(), b.transform.tx(), 0);
        assertEquals(a.iterations, b.iterations);
    }

    @Test
    void iterationCountFollowsTheStandardFormula() {
        LrpRansac ransac = new LrpRansac(2, 4, 20, 0.99, 100000, 1.5, 10, 10);
        // N = log(0.01) / log(1 - 0.2^2) = 112.8
        assertEquals(113, ransac.requiredIterations(0.2));
        assertEquals(100000, ransac.requiredIterations(0));
    }

    @Test
    void keepsTheRunnerUpThatMovesAnotherPartAsAnAlternative() {
        // two blobs far apart, moved differently; matches right on both
        PointSet a = Shapes.blob(300);
        double[] x = new double[600], y = new double[600];
        RigidTransform ta = new RigidTransform(0.2, 10, -5), tb = new RigidTransform(-0.9, 700, 260);
        double[] qx = new double[600], qy = new double[600];
        for (int i = 0; i < 300; i++) {
            x[i] = a.x(i);
            y[i] = a.y(i);
            x[i + 300] = a.x(i) + 400;
            y[i + 300] = a.y(i) * 0.8;
        }
        for (int i = 0; i < 600; i++) {
            RigidTransform t = i < 300 ? ta : tb;
            qx[i] = t.applyX(x[i], y[i]);
            qy[i] = t.applyY(x[i], y[i]);
        }
        PointSet p = new PointSet(x, y), q = new PointSet(qx, qy);
        Random r = new Random(3);
        int[] s = new int[120], t = new int[120];
        for (int k = 0; k < 120; k++) {
            s[k] = k < 80 ? r.nextInt(300) : 300 + r.nextInt(300);
            t[k] = s[k];
        }
        int[] all = new int[600];
        for (int i = 0; i < 600; i++) {
            all[i] = i;
        }
        LrpRansac ransac = new LrpRansac(2, 4, 20, 0.999, 2000, 1.5, 10, 10);
        LrpRansac.Result res = ransac.run(new Subset(p, all, 4), new Subset(q, all, 4), new Correspondences(s, t),
                new Random(1));
        double wa = Math.toDegrees(0.2), wb = Math.toDegrees(-0.9);
        boolean winnerA = Math.abs(res.transform.angleDegrees() - wa) < 0.2;
        assertTrue(winnerA || Math.abs(res.transform.angleDegrees() - wb) < 0.2, "winner " + res.transform);
        double other = winnerA ? wb : wa;
        boolean found = false;
        for (RigidTransform alt : res.alternatives) {
            found |= Math.abs(alt.angleDegrees() - other) < 0.5;
            assertTrue(Math.abs(alt.angleDegrees() - res.transform.angleDegrees()) > 0.5
                    || Math.hypot(alt.tx() - res.transform.tx(), alt.ty() - res.transform.ty()) > 8,
                    "an alternative repeats the winner");
        }
        assertTrue(found, "the other blob's motion is not among " + res.alternatives);
    }
}
