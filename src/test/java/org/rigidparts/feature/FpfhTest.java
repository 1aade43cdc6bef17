package org.rigidparts.feature;

import org.rigidparts.core.Neighbourhoods;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

class FpfhTest {
    private static double[] fpfh(PointSet p, boolean oriented, HistogramLayout layout) {
        Neighbourhoods nn = Neighbourhoods.build(p, Integer.MAX_VALUE, 6);
        Normals n = Normals.estimate(p, nn);
        if (oriented) {
            n = n.oriented(nn);
        }
        return Fpfh.compute(p, n, oriented, Neighbourhoods.build(p, Integer.MAX_VALUE, 15), layout, 11);
    }

    @Test
    void invariantUnderRotationAndTranslation() {
        PointSet p = Shapes.blob(400);
        PointSet q = Shapes.moved(p, new RigidTransform(Math.toRadians(73), 40, -25));
        for (HistogramLayout layout : HistogramLayout.values()) {
            double[] a = fpfh(p, false, layout), b = fpfh(q, false, layout);
            int bins = layout.bins(11);
            int same = 0;
            for (int i = 0; i < p.size(); i++) {
                double d = 0;
                for (int k = 0; k < bins; k++) {
                    d = Math.max(d, Math.abs(a[i * bins + k] - b[i * bins + k]));
                }
                same += d < 1e-6 ? 1 : 0;
            }
            // a pair feature landing exactly on a bin edge may round either way; nearly all agree
            assertTrue(same >= 0.99 * p.size(), layout + ": " + same + " of " + p.size());
        }
    }

    @Test
    void eachFeatureBlockSumsToOneHundred() {
        PointSet p = Shapes.blob(300);
        double[] h = fpfh(p, false, HistogramLayout.SEPARATE);
        for (int i = 0; i < p.size(); i++) {
            double phi = 0, theta = 0;
            for (int k = 0; k < 11; k++) {
                phi += h[i * 22 + k];
                theta += h[i * 22 + 11 + k];
            }
            assertEquals(100, phi, 1e-9);
            assertEquals(100, theta, 1e-9);
        }
    }

    @Test
    void normalsOfACircleAreRadial() {
        int n = 200;
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = 50 * Math.cos(2 * Math.PI * i / n);
            y[i] = 50 * Math.sin(2 * Math.PI * i / n);
        }
        PointSet p = new PointSet(x, y);
        Normals normals = Normals.estimate(p, Neighbourhoods.build(p, Integer.MAX_VALUE, 5));
        for (int i = 0; i < n; i++) {
            double dot = normals.x(i) * x[i] / 50 + normals.y(i) * y[i] / 50;
            assertEquals(1, Math.abs(dot), 1e-3);
        }
        Normals oriented = normals.oriented(Neighbourhoods.build(p, Integer.MAX_VALUE, 5));
        double first = Math.signum(oriented.x(0) * x[0] + oriented.y(0) * y[0]);
        for (int i = 0; i < n; i++) {
            assertEquals(first, Math.signum(oriented.x(i) * x[i] + oriented.y(i) * y[i]), 0, "point " + i);
        }
    }

    @Test
    void kNearestNeighbourhoodsHoldKPoints() {
        PointSet p = Shapes.blob(100);
        Neighbourhoods nb = Neighbourhoods.build(p, 4, Double.POSITIVE_INFINITY);
        for (int i = 0; i < p.size(); i++) {
            assertEquals(4, nb.count(i));
            assertTrue(nb.distance(i, 0) <= nb.distance(i, 3));
        }
    }
}
