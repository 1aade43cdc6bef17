package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class MomentsTest {
    @Test
    void orientationIsTheMajorAxis() {
        for (double deg : new double[] {-80, -30, 0, 20, 60, 89}) {
            double t = Math.toRadians(deg);
            int n = 50;
            double[] x = new double[n], y = new double[n];
            for (int i = 0; i < n; i++) {
                // a thin band: 25 positions along the axis, each at +1 and -1 across it
                double s = (i / 2) - 12;
                double w = (i % 2 == 0 ? 1 : -1);
                x[i] = 10 + s * Math.cos(t) - w * Math.sin(t);
                y[i] = 20 + s * Math.sin(t) + w * Math.cos(t);
            }
            Moments m = Moments.of(new PointSet(x, y));
            assertEquals(deg, Math.toDegrees(m.orientation()), 1e-6);
        }
    }
}
