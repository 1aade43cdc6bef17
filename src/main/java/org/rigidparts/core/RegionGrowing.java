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

    /**
     * Every point's neighbours within a radius (itself included), listed
     * once: growing over the same points many times with different masks,
     * as RANSAC's scoring and the discovery's clusters do, then reads
     * arrays instead of searching the grid for each point each time.
     */
    public static final class Links {
        private final double radius;
        /** The neighbours of point i are to[start[i]] .. to[start[i + 1] - 1]. */
        private final int[] start;
        private final int[] to;

        private Links(double radius, int[] start, int[] to) {
            this.radius = radius;
            this.start = start;
            this.to = to;
        }

        /** The points within {@code radius} of each point, as {@code index} finds them. */
        public static Links of(PointSet points, GridIndex index, double radius) {
            int n = points.size();
            int[] start = new int[n + 1];
            IntList to = new IntList();
            for (int i = 0; i < n; i++) {
                index.forEachWithin(points.x(i), points.y(i), radius, to::add);
                start[i + 1] = to.size();
            }
            return new Links(radius, start, to.toArray());
        }

        public double radius() {
            return radius;
        }
    }

    /**
     * The same components as {@link #grow(PointSet, GridIndex, double, boolean[])}
     * over the points and radius the links were made for: a component is
     * the points one breadth-first search reaches, and its id is fixed by
     * its first point, so the order in which neighbours are listed changes
     * nothing.
     */
    public static Components grow(Links links, boolean[] mask) {
        int n = links.start.length - 1;
        int[] comp = new int[n];
        java.util.Arrays.fill(comp, -1);
        int[] queue = new int[n];
        IntList sizes = new IntList();
        int[] start = links.start, to = links.to;
        for (int seed = 0; seed < n; seed++) {
            if (comp[seed] >= 0 || (mask != null && !mask[seed])) {
                continue;
            }
            int id = sizes.size();
            int head = 0, tail = 0;
            queue[tail++] = seed;
            comp[seed] = id;
            while (head < tail) {
                int p = queue[head++];
                for (int e = start[p], end = start[p + 1]; e < end; e++) {
                    int q = to[e];
                    if (comp[q] < 0 && (mask == null || mask[q])) {
                        comp[q] = id;
                        queue[tail++] = q;
                    }
                }
            }
            sizes.add(tail);
        }
        return new Components(comp, sizes.toArray());
    }

    /**
     * The sizes of {@link #grow(Links, boolean[])}'s components, in the same
     * order, for a caller that needs no more: it clears the mask as it
     * visits the points instead of labelling them, so it needs no label
     * array. The mask ends all false.
     */
    public static int[] componentSizes(Links links, boolean[] mask) {
        int n = links.start.length - 1;
        int[] queue = new int[n];
        IntList sizes = new IntList();
        int[] start = links.start, to = links.to;
        for (int seed = 0; seed < n; seed++) {
            if (!mask[seed]) {
                continue;
            }
            int head = 0, tail = 0;
            queue[tail++] = seed;
            mask[seed] = false;
            while (head < tail) {
                int p = queue[head++];
                for (int e = start[p], end = start[p + 1]; e < end; e++) {
                    int q = to[e];
                    if (mask[q]) {
                        mask[q] = false;
                        queue[tail++] = q;
                    }
                }
            }
            sizes.add(tail);
        }
        return sizes.toArray();
    }

    /**
     * The same components as {@link #grow(PointSet, GridIndex, double, boolean[])}
     * with a mask of {@code members} (ascending), found cell by cell: with
     * cells a little narrower than radius / sqrt 2, any two points of one cell
     * are linked, and points of two cells can only be linked when the cells
     * lie at most two apart in each direction. So two cells are joined at the
     * first pair of their points within the radius, once, and no point's
     * neighbourhood is ever listed: for a radius of many point spacings (a
     * part's pieces far apart) that is most of the work of the search.
     */
    public static Components ofMembers(PointSet points, int[] members, double radius) {
        int n = points.size(), m = members.length;
        int[] comp = new int[n];
        java.util.Arrays.fill(comp, -1);
        if (m == 0) {
            return new Components(comp, new int[0]);
        }
        double minX = Double.POSITIVE_INFINITY, minY = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY, maxY = Double.NEGATIVE_INFINITY;
        for (int i : members) {
            minX = Math.min(minX, points.x(i));
            minY = Math.min(minY, points.y(i));
            maxX = Math.max(maxX, points.x(i));
            maxY = Math.max(maxY, points.y(i));
        }
        // the margin keeps two points of one cell strictly within the radius, rounding included
        double cell = radius / Math.sqrt(2) * (1 - 1e-9);
        double spanX = (maxX - minX) / cell, spanY = (maxY - minY) / cell;
        if (!(cell > 0) || !(spanX < CELL_LIMIT && spanY < CELL_LIMIT) || m >= 1 << MEMBER_BITS) {
            boolean[] mask = new boolean[n];
            for (int i : members) {
                mask[i] = true;
            }
            return grow(points, new GridIndex(points, Math.max(radius, 1e-9)), radius, mask);
        }
        // members sorted by cell, row by row: cell number above, member slot below
        long[] order = new long[m];
        for (int k = 0; k < m; k++) {
            int i = members[k];
            long gx = (long) Math.floor((points.x(i) - minX) / cell), gy = (long) Math.floor((points.y(i) - minY) / cell);
            order[k] = (gy << CELL_BITS | gx) << MEMBER_BITS | k;
        }
        java.util.Arrays.sort(order);
        // the runs of one cell: cells[c] its number, start[c] .. start[c + 1] - 1 its slots in order
        long[] cells = new long[m];
        int[] start = new int[m + 1];
        int count = 0;
        for (int s = 0; s < m; s++) {
            long c = order[s] >>> MEMBER_BITS;
            if (count == 0 || cells[count - 1] != c) {
                cells[count] = c;
                start[count++] = s;
            }
        }
        start[count] = m;
        int[] parent = new int[count];
        for (int c = 0; c < count; c++) {
            parent[c] = c;
        }
        double r2 = radius * radius;
        long mask = (1L << CELL_BITS) - 1;
        for (int a = 0; a < count; a++) {
            long ax = cells[a] & mask, ay = cells[a] >>> CELL_BITS;
            // half the neighbourhood: the cells after this one in the sorted order
            for (int dy = 0; dy <= 2; dy++) {
                for (int dx = -2; dx <= 2; dx++) {
                    if ((dy == 0 && dx <= 0) || ax + dx < 0 || ax + dx > mask) {
                        continue;
                    }
                    int b = java.util.Arrays.binarySearch(cells, a + 1, count, (ay + dy) << CELL_BITS | (ax + dx));
                    if (b < 0 || root(parent, a) == root(parent, b)) {
                        continue;
                    }
                    if (linked(points, members, order, start, a, b, r2)) {
                        parent[root(parent, a)] = root(parent, b);
                    }
                }
            }
        }
        int[] cellOf = new int[m];
        for (int c = 0; c < count; c++) {
            for (int s = start[c]; s < start[c + 1]; s++) {
                cellOf[(int) (order[s] & ((1L << MEMBER_BITS) - 1))] = c;
            }
        }
        // numbered in order of their first member, as grow numbers them by their first point
        int[] idOfRoot = new int[count];
        java.util.Arrays.fill(idOfRoot, -1);
        int[] sizes = new int[count];
        int ids = 0;
        for (int k = 0; k < m; k++) {
            int r = root(parent, cellOf[k]);
            if (idOfRoot[r] < 0) {
                idOfRoot[r] = ids++;
            }
            comp[members[k]] = idOfRoot[r];
            sizes[idOfRoot[r]]++;
        }
        return new Components(comp, java.util.Arrays.copyOf(sizes, ids));
    }

    /** Cells per direction at most in {@link #ofMembers}; beyond, the plain search. */
    private static final double CELL_LIMIT = 1 << 20;
    private static final int CELL_BITS = 21;
    private static final int MEMBER_BITS = 21;

    private static int root(int[] parent, int c) {
        while (parent[c] != c) {
            parent[c] = parent[parent[c]];
            c = parent[c];
        }
        return c;
    }

    /** Whether some member of cell a lies within the radius (squared: r2, inclusive) of one of cell b. */
    private static boolean linked(PointSet points, int[] members, long[] order, int[] start, int a, int b,
            double r2) {
        long slot = (1L << MEMBER_BITS) - 1;
        for (int s = start[a]; s < start[a + 1]; s++) {
            int i = members[(int) (order[s] & slot)];
            double x = points.x(i), y = points.y(i);
            for (int t = start[b]; t < start[b + 1]; t++) {
                int j = members[(int) (order[t] & slot)];
                double dx = points.x(j) - x, dy = points.y(j) - y;
                if (dx * dx + dy * dy <= r2) {
                    return true;
                }
            }
        }
        return false;
    }
}
