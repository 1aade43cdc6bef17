package org.rigidparts.core;

/**
 * Connected components of a point set under a distance threshold: two points
 * are linked when they are at most {@code radius} apart (thesis Algorithm 3.1).
 * A breadth-first search over a {@link GridIndex}, so each point is expanded
 * once: expected O(n).
 */
public final class RegionGrowing {
    private RegionGrowing() {
    }

    /** Result: a component id per point, 0-based, numbered in order of their first point. */
    public static final class Components {
        private final int[] componentOf;
        private final int[] sizes;

        Components(int[] componentOf, int[] sizes) {
            this.componentOf = componentOf;
            this.sizes = sizes;
        }

        public int count() {
            return sizes.length;
        }

        public int componentOf(int point) {
            return componentOf[point];
        }

        public int size(int component) {
            return sizes[component];
        }

        /** The largest component; the lowest id among equals. */
        public int largest() {
            int best = -1;
            for (int c = 0; c < sizes.length; c++) {
                if (best < 0 || sizes[c] > sizes[best]) {
                    best = c;
                }
            }
            return best;
        }

        /** Point indices of one component, ascending. */
        public int[] members(int component) {
            int[] m = new int[sizes[component]];
            int k = 0;
            for (int i = 0; i < componentOf.length; i++) {
                if (componentOf[i] == component) {
                    m[k++] = i;
                }
            }
            return m;
        }
    }

    public static Components grow(PointSet points, double radius) {
        return grow(points, new GridIndex(points, Math.max(radius, 1e-9)), radius, null);
    }

    /**
     * Grows components over the points whose {@code mask} entry is true (all
     * points when {@code mask} is null). Masked-out points get component -1.
     */
    public static Components grow(PointSet points, GridIndex index, double radius, boolean[] mask) {
        int n = points.size();
        int[] comp = new int[n];
        java.util.Arrays.fill(comp, -1);
        int[] queue = new int[n];
        IntList sizes = new IntList();
        for (int seed = 0; seed < n; seed++) {
            if (comp[seed] >= 0 || (mask != null && !mask[seed])) {
                continue;
            }
            final int id = sizes.size();
            int head = 0;
            final int[] tail = {0};
            queue[tail[0]++] = seed;
            comp[seed] = id;
            while (head < tail[0]) {
                int p = queue[head++];
                index.forEachWithin(points.x(p), points.y(p), radius, q -> {
                    if (comp[q] < 0 && (mask == null || mask[q])) {
                        comp[q] = id;
                        queue[tail[0]++] = q;
                    }
                });
            }
            sizes.add(tail[0]);
        }
        return new Components(comp, sizes.toArray());
    }
}
