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

    @Test
    void theUnitWeightFitIsTheWeightedFitWithOnesToTheBit() {
        Random r = new Random(8);
        for (int trial = 0; trial < 50; trial++) {
            int n = 3 + r.nextInt(200);
            double[] x = new double[n], y = new double[n], u = new double[n], v = new double[n], w = new double[n];
            int[] ia = new int[n], ib = new int[n];
            for (int k = 0; k < n; k++) {
                x[k] = r.nextDouble() * 300;
                y[k] = Math.rint(r.nextDouble() * 300);
                u[k] = r.nextDouble() * 300;
                v[k] = r.nextGaussian() * 40;
                w[k] = 1;
                ia[k] = k;
                ib[k] = n - 1 - k;
            }
            PointSet a = new PointSet(x, y), b = new PointSet(u, v);
            double[] bx = new double[n], by = new double[n];
            for (int k = 0; k < n; k++) {
                bx[k] = u[ib[k]];
                by[k] = v[ib[k]];
            }
            RigidTransform unit = Procrustes.fit(a, ia, b, ib, n);
            RigidTransform weighted = Procrustes.fitWeighted(x, y, bx, by, w, n);
            assertEquals(Double.doubleToLongBits(weighted.angle()), Double.doubleToLongBits(unit.angle()));
            assertEquals(Double.doubleToLongBits(weighted.tx()), Double.doubleToLongBits(unit.tx()));
            assertEquals(Double.doubleToLongBits(weighted.ty()), Double.doubleToLongBits(unit.ty()));
        }
    }
}
