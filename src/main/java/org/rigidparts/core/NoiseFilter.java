package org.rigidparts.core;

/** Removes noise specks from a pose by region growing (thesis 3.1, Algorithm 3.1). */
public final class NoiseFilter {
    private NoiseFilter() {
    }

    /**
     * Indices, ascending, of the points in every cluster that has at least
     * {@code keepFraction} times as many points as the largest cluster, and of
     * every smaller cluster that those enclose. The thesis kept only the
     * largest cluster; keeping all large ones means that an object whose hull
     * falls apart into pieces is not thrown away. What the object encloses is
     * part of it, not noise: the rim of a hole in a filled silhouette, or a
     * mark drawn inside an outline, moves with the part around it.
     */
    public static int[] keep(PointSet points, double radius, double keepFraction) {
        if (points.size() == 0) {
            return new int[0];
        }
        RegionGrowing.Components c = RegionGrowing.grow(points, radius);
        int largest = c.size(c.largest());
        double min = keepFraction * largest;
        boolean[] keepComponent = new boolean[c.count()];
        boolean anySmall = false;
        for (int k = 0; k < c.count(); k++) {
            keepComponent[k] = c.size(k) >= min;
            anySmall |= !keepComponent[k];
        }
        if (anySmall) {
            Silhouette object = new Silhouette(points.subset(members(c, keepComponent, points.size())), radius);
            keepEnclosed(points, c, keepComponent, object);
        }
        return members(c, keepComponent, points.size());
    }

    /** Indices, ascending, of the points in the marked clusters. */
    private static int[] members(RegionGrowing.Components c, boolean[] marked, int n) {
        IntList out = new IntList(n);
        for (int i = 0; i < n; i++) {
            if (marked[c.componentOf(i)]) {
                out.add(i);
            }
        }
        return out.toArray();
    }

    /** Marks each small cluster whose every point the large clusters' silhouette encloses. */
    private static void keepEnclosed(PointSet points, RegionGrowing.Components c, boolean[] keepComponent,
            Silhouette object) {
        boolean[] outside = new boolean[c.count()];
        for (int i = 0; i < points.size(); i++) {
            int k = c.componentOf(i);
            if (!keepComponent[k] && !outside[k] && !object.encloses(points.x(i), points.y(i))) {
                outside[k] = true;
            }
        }
        for (int k = 0; k < c.count(); k++) {
            keepComponent[k] |= !outside[k];
        }
    }
}
