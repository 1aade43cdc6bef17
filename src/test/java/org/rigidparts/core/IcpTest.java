package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class IcpTest {
    /** Points along an egg-shaped curve. */
    private static PointSet ellipse(double a, double b, int n) {
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            double t = 2 * Math.PI * i / n;
            x[i] = 200 + a * Math.cos(t);
            y[i] = 150 + b * Math.sin(t) + 0.3 * a * Math.cos(t) * Math.cos(t);
        }
        return new PointSet(x, y);
    }

    /**
     * Point-to-point ICP stops in a local minimum when the samples of the two
     * sets are offset along the curve; with dense samples (about 0.4 px apart)
     * that bias is small.
     */
    @Test
    void recoversASmallRigidMotionFromTheIdentity() {
        PointSet a = ellipse(80, 30, 1000);
        RigidTransform truth = RigidTransform.rotationAbout(Math.toRadians(8), 200, 150)
                .after(new RigidTransform(0, 0, 0));
        PointSet b = a.transformed(new RigidTransform(truth.angle(), truth.tx() + 4, truth.ty() - 3));
        Icp.Result r = new Icp(100).register(a, b, RigidTransform.IDENTITY);
        assertEquals(8, r.transform().angleDegrees(), 0.25);
        assertTrue(r.symmetricError() < 0.1, "error " + r.symmetricError());
    }

    @Test
    void trimmedErrorIgnoresAFewOutliers() {
        PointSet a = ellipse(80, 30, 100);
        double[] x = a.xs(), y = a.ys();
        for (int i = 0; i < 5; i++) {
            y[i] += 300; // five points that moved with some other part
        }
        PointSet b = new PointSet(x, y);
        double plain = new Icp(20).register(a, b, RigidTransform.IDENTITY).symmetricError();
        double trimmed = new Icp(20, 0.1).register(a, b, RigidTransform.IDENTITY).symmetricError();
        assertTrue(plain > 1000, "plain " + plain);
        assertTrue(trimmed < 1, "trimmed " + trimmed);
    }

    @Test
    void aRegistrationThatMustBeatAnErrorSkipsOnlyTheBackwardErrorAndOnlyWhenItLoses() {
        Random r = new Random(11);
        int n = 80;
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            double a = 2 * Math.PI * i / n;
            x[i] = 50 * Math.cos(a) + r.nextGaussian();
            y[i] = 20 * Math.sin(a) + r.nextGaussian();
        }
        PointSet src = new PointSet(x, y);
        PointSet dst = src.transformed(new RigidTransform(0.2, 3, -2));
        KdTree tree = new KdTree(dst);
        Icp icp = new Icp(50);
        Icp.Result full = icp.register(src, dst, tree, RigidTransform.IDENTITY);
        Icp.Result loses = icp.register(src, dst, tree, RigidTransform.IDENTITY, full.forwardError());
        Icp.Result wins = icp.register(src, dst, tree, RigidTransform.IDENTITY, full.forwardError() * 2 + 1);
        assertEquals(full.forwardError(), loses.forwardError(), 0.0);
        assertEquals(full.transform().angle(), loses.transform().angle(), 0.0);
        assertEquals(Double.POSITIVE_INFINITY, loses.backwardError());
        assertEquals(full.backwardError(), wins.backwardError(), 0.0);
        assertEquals(full.symmetricError(), wins.symmetricError(), 0.0);
    }
}
