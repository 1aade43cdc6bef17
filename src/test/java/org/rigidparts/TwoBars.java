package org.rigidparts;

import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

/**
 * Two bars end to end, every px of their outline a point; in pose 2 the second
 * turns by {@code degrees} about the joint at x = 100.
 */
public final class TwoBars {
    private TwoBars() {
    }

    public static final double JOINT_X = 100;

    /** The two poses; {@code truth[0]} and {@code truth[1]} receive each point's bar, 1 or 2. */
    public static PointSet[] make(double degrees, int[][] truth) {
        int n = 0;
        double[] x1 = new double[2000], y1 = new double[2000];
        int[] t = new int[2000];
        for (int bar = 1; bar <= 2; bar++) {
            double x0 = bar == 1 ? 0 : JOINT_X, xe = bar == 1 ? JOINT_X : 200;
            for (double x = x0; x < xe; x++) {
                for (double y : new double[] {-10, 10}) {
                    x1[n] = x;
                    y1[n] = y;
                    t[n++] = bar;
                }
            }
            double end = bar == 1 ? 0 : 199;
            for (double y = -9; y <= 9; y++) {
                x1[n] = end;
                y1[n] = y;
                t[n++] = bar;
            }
        }
        PointSet p1 = new PointSet(java.util.Arrays.copyOf(x1, n), java.util.Arrays.copyOf(y1, n));
        RigidTransform turn = RigidTransform.rotationAbout(Math.toRadians(degrees), JOINT_X, 0);
        double[] x2 = new double[n], y2 = new double[n];
        for (int i = 0; i < n; i++) {
            RigidTransform m = t[i] == 1 ? RigidTransform.IDENTITY : turn;
            x2[i] = m.applyX(p1.x(i), p1.y(i));
            y2[i] = m.applyY(p1.x(i), p1.y(i));
        }
        truth[0] = java.util.Arrays.copyOf(t, n);
        truth[1] = java.util.Arrays.copyOf(t, n);
        return new PointSet[] {p1, new PointSet(x2, y2)};
    }
}
