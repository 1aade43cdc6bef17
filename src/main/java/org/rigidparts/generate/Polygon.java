package org.rigidparts.generate;

import java.util.Arrays;

/**
 * A filled simple polygon in a part's own frame, convex or not: its corners
 * in order. A pixel centre inside it by the even-odd rule is covered; one on
 * its outline only on the outline's left and lower side, as half-open
 * intervals have it, so that a polygon covers as many pixels as its area.
 */
public final class Polygon implements PartShape {
    private final double[] x;
    private final double[] y;

    /** @param corners {x0, y0, x1, y1, ...}, at least three corners, in order around the outline */
    public Polygon(double... corners) {
        if (corners.length < 6 || corners.length % 2 != 0) {
            throw new IllegalArgumentException("a polygon needs three corners or more: " + corners.length / 2);
        }
        int n = corners.length / 2;
        x = new double[n];
        y = new double[n];
        for (int k = 0; k < n; k++) {
            x[k] = corners[2 * k];
            y[k] = corners[2 * k + 1];
        }
    }

    public int corners() {
        return x.length;
    }

    /** Corner k as {x, y}. */
    public double[] corner(int k) {
        return new double[] {x[k], y[k]};
    }

    @Override
    public Polygon scaled(double s) {
        double[] c = new double[2 * x.length];
        for (int k = 0; k < x.length; k++) {
            c[2 * k] = x[k] * s;
            c[2 * k + 1] = y[k] * s;
        }
        return new Polygon(c);
    }

    @Override
    public double reach() {
        double r = 0;
        for (int k = 0; k < x.length; k++) {
            r = Math.max(r, Math.hypot(x[k], y[k]));
        }
        return r;
    }

    /** Twice the signed area: positive when the corners run counter-clockwise (y up). */
    double doubleArea() {
        double a = 0;
        for (int k = 0, j = x.length - 1; k < x.length; j = k++) {
            a += x[j] * y[k] - x[k] * y[j];
        }
        return a;
    }

    @Override
    public void paint(int[] owner, int width, int height, int label, double[] frame) {
        int n = x.length;
        double c = frame[0], s = frame[1];
        double[] wx = new double[n], wy = new double[n];
        double minY = Double.POSITIVE_INFINITY, maxY = Double.NEGATIVE_INFINITY;
        for (int k = 0; k < n; k++) {
            wx[k] = c * x[k] - s * y[k] + frame[2];
            wy[k] = s * x[k] + c * y[k] + frame[3];
            minY = Math.min(minY, wy[k]);
            maxY = Math.max(maxY, wy[k]);
        }
        int y0 = Math.max(0, (int) Math.ceil(minY)), y1 = Math.min(height - 1, (int) Math.ceil(maxY) - 1);
        double[] cross = new double[n];
        for (int py = y0; py <= y1; py++) {
            // the outline's crossings of this row of pixel centres, left to right
            int m = 0;
            for (int k = 0, j = n - 1; k < n; j = k++) {
                if ((wy[k] > py) != (wy[j] > py)) {
                    cross[m++] = wx[j] + (py - wy[j]) * (wx[k] - wx[j]) / (wy[k] - wy[j]);
                }
            }
            Arrays.sort(cross, 0, m);
            for (int i = 0; i + 1 < m; i += 2) {
                int xa = Math.max(0, (int) Math.ceil(cross[i]));
                int xb = Math.min(width - 1, (int) Math.ceil(cross[i + 1]) - 1);
                for (int px = xa; px <= xb; px++) {
                    owner[py * width + px] = label;
                }
            }
        }
    }
}
