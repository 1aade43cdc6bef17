package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class OppositePointsTest {
    /** The outline of a w x h rectangle with its corner at (x0, y0), sampled every {@code step} px. */
    private static void rectangle(PointsBuilder out, double x0, double y0, double w, double h, double step) {
        for (double t = 0; t < w; t += step) {
            out.add(x0 + t, y0);
            out.add(x0 + w - t, y0 + h);
        }
        for (double t = 0; t < h; t += step) {
            out.add(x0 + w, y0 + t);
            out.add(x0, y0 + h - t);
        }
    }

    /** Collects coordinates without boxing them. */
    private static final class PointsBuilder {
        double[] x = new double[16];
        double[] y = new double[16];
        int n;

        void add(double px, double py) {
            if (n == x.length) {
                x = java.util.Arrays.copyOf(x, 2 * n);
                y = java.util.Arrays.copyOf(y, 2 * n);
            }
            x[n] = px;
            y[n++] = py;
        }

        PointSet build() {
            return new PointSet(java.util.Arrays.copyOf(x, n), java.util.Arrays.copyOf(y, n));
        }
    }

    /** Checks that every long-side point of a 200 x 16 bar, off its ends, faces the point straight across. */
    private static void barSidesFaceEachOther(double step) {
        PointsBuilder b = new PointsBuilder();
        rectangle(b, 50, 50, 200, 16, step);
        PointSet bar = b.build();
        double radius = 1.5 * step;
        int[] opposite = OppositePoints.find(bar, new Silhouette(bar, radius), 4.5 * step, 60);
        int checked = 0;
        for (int i = 0; i < bar.size(); i++) {
            boolean longSide = bar.y(i) == 50 || bar.y(i) == 66;
            if (!longSide || bar.x(i) < 70 || bar.x(i) > 230) {
                continue;
            }
            checked++;
            int j = opposite[i];
            assertTrue(j >= 0, "a point at x = " + bar.x(i) + " has an opposite point");
            assertEquals(16, Math.abs(bar.y(j) - bar.y(i)), 1e-9, "it lies on the other side");
            assertTrue(Math.abs(bar.x(j) - bar.x(i)) <= step, "and straight across, within a sample spacing");
        }
        assertTrue(checked > 20);
    }

    @Test
    void theTwoSidesOfADenselySampledBarFaceEachOther() {
        // discs of 1.5 px leave the inside open: the ray crosses an enclosed region
        barSidesFaceEachOther(1);
    }

    @Test
    void theTwoSidesOfATracedBarFaceEachOtherThoughTheDiscsMergeAcrossIt() {
        // discs of 10.5 px cover the whole 16 px width: nothing is enclosed
        barSidesFaceEachOther(7);
    }

    @Test
    void noPointIsLinkedAcrossMoreThanTheLongestChord() {
        int n = 400;
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            double a = 2 * Math.PI * i / n;
            x[i] = 100 + 50 * Math.cos(a);
            y[i] = 100 + 50 * Math.sin(a);
        }
        PointSet circle = new PointSet(x, y);
        int[] opposite = OppositePoints.find(circle, new Silhouette(circle, 1.5), 4, 60);
        for (int i = 0; i < n; i++) {
            assertEquals(-1, opposite[i], "the diameter, 100 px, is longer than 60 px");
        }
    }

    /** Whether (x, y) lies strictly inside the 16 px wide bar along the direction at {@code angle} through (100, 100). */
    private static boolean insideBar(double x, double y, double angle) {
        double dx = x - 100, dy = y - 100;
        double along = dx * Math.cos(angle) + dy * Math.sin(angle);
        double across = -dx * Math.sin(angle) + dy * Math.cos(angle);
        return Math.abs(along) < 80 - 1e-9 && Math.abs(across) < 8 - 1e-9;
    }

    @Test
    void anEdgeOfACrossingBarIsNotTakenForTheOtherSide() {
        // two bars 160 x 16 crossing at 45 degrees through (100, 100), like the blades of open scissors
        double[] angles = {0, Math.PI / 4};
        PointsBuilder b = new PointsBuilder();
        for (int bar = 0; bar < 2; bar++) {
            double a = angles[bar], c = Math.cos(a), sn = Math.sin(a);
            for (double u = -80; u <= 80; u += 1) {
                for (double v = -8; v <= 8; v += (Math.abs(u) == 80 ? 1 : 16)) {
                    double x = 100 + u * c - v * sn, y = 100 + u * sn + v * c;
                    if (!insideBar(x, y, angles[1 - bar])) {
                        b.add(x, y);
                    }
                }
            }
        }
        PointSet scissors = b.build();
        int[] opposite = OppositePoints.find(scissors, new Silhouette(scissors, 1.5), 4.5, 60);
        int linked = 0;
        for (int i = 0; i < scissors.size(); i++) {
            int j = opposite[i];
            if (j < 0) {
                continue;
            }
            linked++;
            double dx = scissors.x(i) - 100, dy = scissors.y(i) - 100;
            // off the corners with the second bar by more than the tangent fit's radius
            double acrossSecond = (-dx + dy) / Math.sqrt(2);
            boolean onFirstEdge = Math.abs(Math.abs(dy) - 8) < 1e-6 && Math.abs(dx) < 75
                    && Math.abs(acrossSecond) > 8 + 6;
            if (onFirstEdge) {
                double ox = scissors.x(j) - 100, oy = scissors.y(j) - 100;
                assertTrue(Math.abs(Math.abs(oy) - 8) < 1e-6 && Math.abs(oy - dy) > 15,
                        "an edge point of the first bar at (" + scissors.x(i) + ", " + scissors.y(i)
                                + ") faces the first bar's other edge, not (" + scissors.x(j) + ", "
                                + scissors.y(j) + ")");
                assertTrue(Math.abs(ox - dx) <= 1, "straight across");
            }
        }
        assertTrue(linked > 200, linked + " points are linked");
    }
}
