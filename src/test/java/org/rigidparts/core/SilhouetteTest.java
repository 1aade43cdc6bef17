package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class SilhouetteTest {
    /** Points every {@code step} degrees on a circle of radius 50 about (100, 100), from 0 up to {@code end}. */
    private static PointSet arc(double step, double end) {
        int n = (int) Math.floor(end / step) + 1;
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            double a = Math.toRadians(i * step);
            x[i] = 100 + 50 * Math.cos(a);
            y[i] = 100 + 50 * Math.sin(a);
        }
        return new PointSet(x, y);
    }

    @Test
    void aClosedHullSampledSparselyEnclosesItsInsideOnly() {
        // 36 points 8.7 px apart: discs of radius 5 close the gaps
        Silhouette s = new Silhouette(arc(10, 350), 5);
        assertTrue(s.encloses(100, 100), "the centre");
        assertTrue(s.encloses(130, 90), "inside, off the centre");
        assertFalse(s.encloses(150, 100), "on the hull");
        assertFalse(s.encloses(170, 100), "outside");
        assertFalse(s.encloses(-500, 100), "far outside the grid");
    }

    @Test
    void aHullWithAGapWiderThanTheDiscsEnclosesNothing() {
        // a quarter of the circle is missing
        Silhouette s = new Silhouette(arc(10, 270), 5);
        assertFalse(s.encloses(100, 100));
        assertFalse(s.encloses(130, 90));
    }

    @Test
    void aPointSetKeepsTheSilhouetteItWasLastAskedFor() {
        PointSet p = arc(10, 350);
        Silhouette s = p.silhouette(5);
        assertSame(s, p.silhouette(5));
        assertTrue(p.silhouette(6).radius() == 6);
    }
}
