package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

class ProcrustesTest {
    @Test
    void rotatedCopyGivesItsAngleBack() {
        Random r = new Random(5);
        int n = 60;
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = r.nextDouble() * 100;
            y[i] = r.nextDouble() * 50;
        }
        PointSet a = new PointSet(x, y);
        int[] idx = new int[n];
        for (int i = 0; i < n; i++) {
            idx[i] = i;
        }
        for (double deg : new double[] {-170, -90, -12.5, 0, 3, 45, 135, 179}) {
            RigidTransform truth = new RigidTransform(Math.toRadians(deg), 17, -4);
            PointSet b = a.transformed(truth);
            RigidTransform fit = Procrustes.fit(a, idx, b, idx);
            assertEquals(deg, fit.angleDegrees(), 1e-9);
            assertEquals(17, fit.tx(), 1e-9);
            assertEquals(-4, fit.ty(), 1e-9);
        }
    }
}
