package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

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
}
