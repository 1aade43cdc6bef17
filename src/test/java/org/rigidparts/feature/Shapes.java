package org.rigidparts.feature;

import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

/** Small synthetic clouds for the feature tests. */
final class Shapes {
    private Shapes() {
    }

    /** An asymmetric closed curve with lobes of different curvature, about 1.5 px between points. */
    static PointSet blob(int n) {
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            double t = 2 * Math.PI * i / n;
            double rad = 80 + 18 * Math.cos(3 * t) + 9 * Math.sin(5 * t + 0.7) + 5 * Math.cos(t);
            x[i] = 200 + rad * Math.cos(t);
            y[i] = 200 + rad * Math.sin(t);
        }
        return new PointSet(x, y);
    }

    static PointSet moved(PointSet p, RigidTransform t) {
        return p.transformed(t);
    }
}
