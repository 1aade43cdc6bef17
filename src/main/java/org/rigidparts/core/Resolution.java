package org.rigidparts.core;

import java.util.Arrays;

/** Estimates the sampling resolution of a point set (thesis 3.1). */
public final class Resolution {
    private Resolution() {
    }

    /** Points whose nearest neighbour is measured at most; larger sets use every k-th point. */
    static final int MAX_SAMPLES = 20_000;

    /**
     * The median nearest-neighbour distance over the points. The thesis took
     * the median over ten random points; we take every point, or every k-th
     * of more than {@link #MAX_SAMPLES} (their neighbours among all points),
     * which keeps it deterministic. Returns NaN for fewer than two points.
     */
    public static double medianNearestNeighbourDistance(PointSet points) {
        int n = points.size();
        if (n < 2) {
            return Double.NaN;
        }
        GridIndex index = GridIndex.withDefaultCells(points);
        int stride = (n + MAX_SAMPLES - 1) / MAX_SAMPLES;
        int m = (n + stride - 1) / stride;
        double[] d = new double[m];
        for (int k = 0; k < m; k++) {
            int i = k * stride;
            int j = index.nearestExcluding(points.x(i), points.y(i), i);
            d[k] = Math.hypot(points.x(j) - points.x(i), points.y(j) - points.y(i));
        }
        Arrays.sort(d);
        return (m % 2 == 1) ? d[m / 2] : 0.5 * (d[m / 2 - 1] + d[m / 2]);
    }
}
