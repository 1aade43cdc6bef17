package org.rigidparts.core;

/** Removes noise specks from a pose by region growing (thesis 3.1, Algorithm 3.1). */
public final class NoiseFilter {
    private NoiseFilter() {
    }

    /**
     * Indices, ascending, of the points in every cluster that has at least
     * {@code keepFraction} times as many points as the largest cluster. The
     * thesis kept only the largest cluster; keeping all large ones means that
     * an object whose hull falls apart into pieces is not thrown away.
     */
    public static int[] keep(PointSet points, double radius, double keepFraction) {
        if (points.size() == 0) {
            return new int[0];
        }
        RegionGrowing.Components c = RegionGrowing.grow(points, radius);
        int largest = c.size(c.largest());
        double min = keepFraction * largest;
        boolean[] keepComponent = new boolean[c.count()];
        for (int k = 0; k < c.count(); k++) {
            keepComponent[k] = c.size(k) >= min;
        }
        IntList kept = new IntList(points.size());
        for (int i = 0; i < points.size(); i++) {
            if (keepComponent[c.componentOf(i)]) {
                kept.add(i);
            }
        }
        return kept.toArray();
    }
}
