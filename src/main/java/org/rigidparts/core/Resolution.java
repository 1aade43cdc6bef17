package org.rigidparts.core;

import java.util.Arrays;

/** Estimates the sampling resolution of a point set (thesis 3.1). */
public final class Resolution {
    private Resolution() {
    }

    /**
     * The median nearest-neighbour distance over all points. The thesis took the
     * median over ten random points; using every point makes it deterministic.
     * Returns NaN for fewer than two points.
     */
    public static double medianNearestNeighbourDistance(PointSet points) {
        int n = points.size();
        if (n < 2) {
            return Double.NaN;
        }
        GridIndex index = GridIndex.withDefaultCells(points);
        double[] d = new double[n];
        for (int i = 0; i < n; i++) {
            int j = index.nearestExcluding(points.x(i), points.y(i), i);
            d[i] = Math.hypot(points.x(j) - points.x(i), points.y(j) - points.y(i));
        }
        Arrays.sort(d);
        return (n % 2 == 1) ? d[n / 2] : 0.5 * (d[n / 2 - 1] + d[n / 2]);
    }
}
