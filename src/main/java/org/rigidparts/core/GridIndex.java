package org.rigidparts.core;

import java.util.function.IntConsumer;

/**
 * A uniform grid over the points of a {@link PointSet}, for nearest-neighbour
 * and radius queries in expected O(1) each when the cell size is of the order
 * of the point spacing. Points are bucketed once, so the index holds only
 * primitive arrays.
 *
 * <p>Hull points lie along curves, so most cells of a fine grid over a large
 * canvas are empty. When the cells asked for would outnumber four per point,
 * the cells keep the size asked for, in an array up to 65,536 cells (or 48
 * per point, up to 2^20) and else in a hash table of the occupied cells
 * (sparse mode): a hull of 200,000 points on a
 * canvas 40,000 px wide still gets cells of a few pixels. A coarse index over
 * the same points then answers the queries that would look at many cells
 * (far nearest-point queries, large radii).
 */
public final class GridIndex {
    private final PointSet points;
    private final double cellSize;
    private final double originX;
    private final double originY;
    private final int nx;
    private final int ny;
    /** Dense mode: cellStart[c] .. cellStart[c+1]-1 are the slots of cell c in {@link #items}. */
    private final int[] cellStart;
    private final int[] items;
    /** The coordinates of the point in each slot of {@link #items}: a cell's points lie side by side in memory. */
    private final double[] slotX;
    private final double[] slotY;
    /** Sparse mode: open addressing from cell number to its slots [start, end); key -1 is empty. */
    private final long[] tableKey;
    private final int[] tableStart;
    private final int[] tableEnd;
    private final int tableMask;
    private final GridIndex coarse;
    /** See {@link #wider()}; null until a query needs it. */
    private volatile GridIndex wider;
    /** See {@link #tree()}; null until ICP needs it. */
    private volatile KdTree tree;

    /**
     * Fine cells kept in an array rather than a hash table, at most (256 KB):
     * a working set of 1,000 hull points on a canvas of 500 x 500 px keeps
     * cells of 2 px without a hash lookup per cell visited.
     */
    private static final int DENSE_CELLS = 1 << 16;

    /**
     * Beyond {@link #DENSE_CELLS}, fine cells stay in an array while they
     * number at most this many per point, and at most
     * {@link #DENSE_CELLS_MOST} (4 MB): a whole pose of 2,700 points on a
     * canvas of 1,000 x 1,000 px asks for about 100,000 cells of 3 px, and
     * its queries then read a row's span at once instead of looking up each
     * cell in the hash table. At most 192 bytes a point, against the
     * table's 30 or so.
     */
    private static final int DENSE_CELLS_PER_POINT = 48;
    private static final int DENSE_CELLS_MOST = 1 << 20;

    /** Rings of fine cells a sparse index looks at itself; wider queries go to its coarse index. */
    private static final int FINE_RINGS = 12;

    public GridIndex(PointSet points, double cellSize) {
        this(points, cellSize, false);
    }

    private GridIndex(PointSet points, double cellSize, boolean denseOnly) {
        if (!(cellSize > 0)) {
            throw new IllegalArgumentException("cell size must be positive: " + cellSize);
        }
        this.points = points;
        int n = points.size();
        double[] b = points.bounds();
        if (n == 0) {
            b = new double[] {0, 0, 0, 0};
        }
        this.originX = b[0];
        this.originY = b[1];
        // A dense array of at most ~4n cells keeps memory linear even for a poor cell size.
        double area = Math.max(1.0, (b[2] - b[0] + 1) * (b[3] - b[1] + 1));
        double minCell = Math.sqrt(area / Math.max(4.0 * n, 1.0));
        long fineX = (long) Math.floor((b[2] - b[0]) / cellSize) + 1, fineY = (long) Math.floor((b[3] - b[1]) / cellSize) + 1;
        boolean fine = !denseOnly && cellSize < minCell && n < (1 << 24) && fineX * fineY < (1L << 39)
                && fineX < Integer.MAX_VALUE && fineY < Integer.MAX_VALUE;
        this.cellSize = fine ? cellSize : Math.max(cellSize, minCell);
        this.nx = (int) Math.floor((b[2] - b[0]) / this.cellSize) + 1;
        this.ny = (int) Math.floor((b[3] - b[1]) / this.cellSize) + 1;
        // fine cells beyond four per point go into an array while it stays small, else a hash table
        long fineCells = (long) nx * ny;
        if (!fine || fineCells <= DENSE_CELLS
                || (fineCells <= (long) DENSE_CELLS_PER_POINT * n && fineCells <= DENSE_CELLS_MOST)) {
            int cells = nx * ny;
            cellStart = new int[cells + 1];
            int[] cellOf = new int[n];
            for (int i = 0; i < n; i++) {
                int c = (int) cellIndex(points.x(i), points.y(i));
                cellOf[i] = c;
                cellStart[c + 1]++;
            }
            for (int c = 0; c < cells; c++) {
                cellStart[c + 1] += cellStart[c];
            }
            items = new int[n];
            int[] fill = new int[cells];
            for (int i = 0; i < n; i++) {
                int c = cellOf[i];
                items[cellStart[c] + fill[c]++] = i;
            }
            slotX = slotCoordinates(points, items, true);
            slotY = slotCoordinates(points, items, false);
            tableKey = null;
            tableStart = null;
            tableEnd = null;
            tableMask = 0;
            coarse = fine ? new GridIndex(points, minCell, true) : null;
            return;
        }
        cellStart = null;
        // sort the points by cell: cell number above, point index below
        long[] order = new long[n];
        for (int i = 0; i < n; i++) {
            order[i] = cellIndex(points.x(i), points.y(i)) << 24 | i;
        }
        java.util.Arrays.sort(order);
        items = new int[n];
        int distinct = 0;
        for (int k = 0; k < n; k++) {
            items[k] = (int) (order[k] & 0xffffff);
            distinct += k == 0 || (order[k] >>> 24) != (order[k - 1] >>> 24) ? 1 : 0;
        }
        slotX = slotCoordinates(points, items, true);
        slotY = slotCoordinates(points, items, false);
        int capacity = Integer.highestOneBit(Math.max(4, 2 * distinct)) << 1;
        tableKey = new long[capacity];
        tableStart = new int[capacity];
        tableEnd = new int[capacity];
        tableMask = capacity - 1;
        java.util.Arrays.fill(tableKey, -1L);
        for (int k = 0; k < n; ) {
            long c = order[k] >>> 24;
            int end = k;
            while (end < n && (order[end] >>> 24) == c) {
                end++;
            }
            int slot = slotOf(c);
            while (tableKey[slot] != -1L) {
                slot = (slot + 1) & tableMask;
            }
            tableKey[slot] = c;
            tableStart[slot] = k;
            tableEnd[slot] = end;
            k = end;
        }
        coarse = new GridIndex(points, minCell, true);
    }

    private static double[] slotCoordinates(PointSet points, int[] items, boolean x) {
        double[] c = new double[items.length];
        for (int s = 0; s < items.length; s++) {
            c[s] = x ? points.x(items[s]) : points.y(items[s]);
        }
        return c;
    }

    private int slotOf(long cell) {
        long h = cell * 0x9E3779B97F4A7C15L;
        return (int) (h >>> 40) & tableMask;
    }

    /** The slot of an occupied cell in the sparse table, -1 for an empty cell. */
    private int find(long cell) {
        int slot = slotOf(cell);
        while (true) {
            long k = tableKey[slot];
            if (k == cell) {
                return slot;
            }
            if (k == -1L) {
                return -1;
            }
            slot = (slot + 1) & tableMask;
        }
    }

    /** First slot in {@link #items} of cell (gx, gy), packed with the end: start << 32 | end. */
    private long range(int gx, int gy) {
        if (cellStart != null) {
            int c = gy * nx + gx;
            return (long) cellStart[c] << 32 | cellStart[c + 1];
        }
        int slot = find((long) gy * nx + gx);
        return slot < 0 ? 0L : (long) tableStart[slot] << 32 | tableEnd[slot];
    }

    /** An index whose cell size suits the point density when the spacing is not yet known. */
    public static GridIndex withDefaultCells(PointSet points) {
        double[] b = points.bounds();
        int n = Math.max(1, points.size());
        double extent = points.size() == 0 ? 1 : Math.max(b[2] - b[0], b[3] - b[1]) + 1;
        // For points along a curve of length ~ 4 * extent this gives a few points per cell.
        return new GridIndex(points, Math.max(1.0, 8.0 * extent / n));
    }

    public PointSet points() {
        return points;
    }

    public double cellSize() {
        return cellSize;
    }

    private long cellIndex(double x, double y) {
        int cx = clamp((int) Math.floor((x - originX) / cellSize), nx);
        int cy = clamp((int) Math.floor((y - originY) / cellSize), ny);
        return (long) cy * nx + cx;
    }

    private static int clamp(int v, int n) {
        return v < 0 ? 0 : (v >= n ? n - 1 : v);
    }

    /** Index of the nearest point to (qx, qy), or -1 when the set is empty. */
    public int nearest(double qx, double qy) {
        return nearestExcluding(qx, qy, -1);
    }

    /** Index of the nearest point other than {@code exclude}, or -1 when there is none. */
    public int nearestExcluding(double qx, double qy, int exclude) {
        return search(qx, qy, exclude, Double.POSITIVE_INFINITY);
    }

    /**
     * Index of the nearest point within {@code maxDistance} (inclusive) of
     * (qx, qy), or -1 when there is none. The same answer as {@link #nearest}
     * whenever that point is close enough, but a query far from every point
     * looks at a few cells only instead of widening its ring across the grid.
     */
    public int nearestWithin(double qx, double qy, double maxDistance) {
        int i = search(qx, qy, -1, maxDistance);
        if (i >= 0) {
            double dx = points.x(i) - qx, dy = points.y(i) - qy;
            if (dx * dx + dy * dy > maxDistance * maxDistance) {
                return -1;
            }
        }
        return i;
    }

    /**
     * True when some point lies within {@code radius} (inclusive) of (qx, qy).
     * A short query stops at the first such point it meets instead of
     * looking for the nearest.
     */
    public boolean anyWithin(double qx, double qy, double radius) {
        if (items.length == 0) {
            return false;
        }
        if ((coarse != null && radius > FINE_RINGS * cellSize) || radius > BOX_CELLS * cellSize) {
            return nearestWithin(qx, qy, radius) >= 0;
        }
        int x0 = Math.max(0, (int) Math.floor((qx - radius - originX) / cellSize));
        int x1 = Math.min(nx - 1, (int) Math.floor((qx + radius - originX) / cellSize));
        int y0 = Math.max(0, (int) Math.floor((qy - radius - originY) / cellSize));
        int y1 = Math.min(ny - 1, (int) Math.floor((qy + radius - originY) / cellSize));
        double r2 = radius * radius;
        for (int gy = y0; gy <= y1 && x0 <= x1; gy++) {
            for (int gx = x0; gx <= x1; gx++) {
                int s, end;
                if (cellStart != null) {
                    // the whole row's span at once
                    s = cellStart[gy * nx + x0];
                    end = cellStart[gy * nx + x1 + 1];
                    gx = x1;
                } else {
                    long range = range(gx, gy);
                    s = (int) (range >>> 32);
                    end = (int) range;
                }
                for (; s < end; s++) {
                    double dx = slotX[s] - qx, dy = slotY[s] - qy;
                    if (dx * dx + dy * dy <= r2) {
                        return true;
                    }
                }
            }
        }
        return false;
    }

    /**
     * The ring search behind the nearest queries: rings of cells around the
     * query's cell, widened until the best point found is closer than any
     * unvisited cell, or until every cell within {@code maxDistance} was seen.
     */
    private int search(double qx, double qy, int exclude, double maxDistance) {
        if (items.length == 0 || (items.length == 1 && exclude == items[0])) {
            return -1;
        }
        // sparse: the fine cells for a query bounded to a few of them, else the coarse index;
        // both give the exact answer, the fine cells with fewer points to look at
        if (coarse == null || maxDistance <= FINE_RINGS * cellSize) {
            if (maxDistance <= BOX_CELLS * cellSize) {
                return box(qx, qy, exclude, maxDistance);
            }
            return rings(qx, qy, exclude, maxDistance);
        }
        return coarse.search(qx, qy, exclude, maxDistance);
    }

    /** Bounded queries up to this many cells wide look at the cells under the query's box in one sweep. */
    private static final int BOX_CELLS = 6;

    /**
     * The nearest point among the cells that the square of half-side
     * {@code maxDistance} around the query touches. Every point within
     * {@code maxDistance} lies in them, so when the answer is farther, no
     * point is within; a short query looks at 4-16 cells instead of the
     * rings' 9-49.
     */
    private int box(double qx, double qy, int exclude, double maxDistance) {
        int x0 = Math.max(0, (int) Math.floor((qx - maxDistance - originX) / cellSize));
        int x1 = Math.min(nx - 1, (int) Math.floor((qx + maxDistance - originX) / cellSize));
        int y0 = Math.max(0, (int) Math.floor((qy - maxDistance - originY) / cellSize));
        int y1 = Math.min(ny - 1, (int) Math.floor((qy + maxDistance - originY) / cellSize));
        if (x0 > x1) {
            return -1;
        }
        int best = -1;
        for (int gy = y0; gy <= y1; gy++) {
            if (cellStart != null) {
                // a row's cells lie side by side in the slots: one sweep over the row's span
                best = closestInSlots(cellStart[gy * nx + x0], cellStart[gy * nx + x1 + 1], exclude, qx, qy, best);
            } else {
                for (int gx = x0; gx <= x1; gx++) {
                    best = closest(gx, gy, exclude, qx, qy, best);
                }
            }
        }
        return best;
    }

    /**
     * The closer to (qx, qy) of {@code best} (-1 for none yet) and the points
     * of cell (gx, gy) other than {@code exclude}; ties go to the lower index,
     * so the answer does not depend on the order the cells are visited in.
     */
    private int closest(int gx, int gy, int exclude, double qx, double qy, int best) {
        long range = range(gx, gy);
        return closestInSlots((int) (range >>> 32), (int) range, exclude, qx, qy, best);
    }

    /** As {@link #closest} over the slots [s, end): a cell, or a row of cells side by side in a dense grid. */
    private int closestInSlots(int s, int end, int exclude, double qx, double qy, int best) {
        double bestD2 = best >= 0 ? d2(best, qx, qy) : Double.POSITIVE_INFINITY;
        for (; s < end; s++) {
            double dx = slotX[s] - qx, dy = slotY[s] - qy;
            double d2 = dx * dx + dy * dy;
            if (d2 <= bestD2) {
                int i = items[s];
                if (i != exclude && (d2 < bestD2 || i < best)) {
                    bestD2 = d2;
                    best = i;
                }
            }
        }
        return best;
    }

    private double d2(int i, double qx, double qy) {
        double dx = points.x(i) - qx, dy = points.y(i) - qy;
        return dx * dx + dy * dy;
    }

    /** The ring search, over the rings within {@code maxDistance}. */
    private int rings(double qx, double qy, int exclude, double maxDistance) {
        int cx = (int) Math.floor((qx - originX) / cellSize);
        int cy = (int) Math.floor((qy - originY) / cellSize);
        // Chebyshev distance, in cells, from the query cell to the grid.
        int rStart = Math.max(0, Math.max(Math.max(-cx, cx - (nx - 1)), Math.max(-cy, cy - (ny - 1))));
        int rEnd = Math.max(Math.max(Math.abs(cx), Math.abs(cx - (nx - 1))),
                Math.max(Math.abs(cy), Math.abs(cy - (ny - 1))));
        if (maxDistance < Double.POSITIVE_INFINITY) {
            // a point in ring r is at least (r - 1) cells away
            rEnd = (int) Math.min(rEnd, Math.floor(maxDistance / cellSize) + 1);
        }
        int best = -1;
        for (int r = rStart; r <= rEnd; r++) {
            if (r > rStart + FINE_RINGS && coarse == null) {
                // far from every point: the same exact answer from cells four times as wide
                return wider().search(qx, qy, exclude, maxDistance);
            }
            int y0 = cy - r, y1 = cy + r;
            for (int gy = Math.max(0, y0); gy <= Math.min(ny - 1, y1); gy++) {
                boolean edgeRow = gy == y0 || gy == y1;
                if (edgeRow && cellStart != null) {
                    int xa = Math.max(0, cx - r), xb = Math.min(nx - 1, cx + r);
                    if (xa <= xb) {
                        best = closestInSlots(cellStart[gy * nx + xa], cellStart[gy * nx + xb + 1], exclude, qx, qy,
                                best);
                    }
                    continue;
                }
                int step = edgeRow ? 1 : 2 * r;
                for (int gx = cx - r; gx <= cx + r; gx += Math.max(1, step)) {
                    if (gx >= 0 && gx < nx) {
                        best = closest(gx, gy, exclude, qx, qy, best);
                    }
                }
            }
            // Every point in ring r+1 or beyond is at least r * cellSize away.
            if (best >= 0 && d2(best, qx, qy) <= (r * cellSize) * (r * cellSize)) {
                break;
            }
        }
        return best;
    }

    /**
     * An index of the same points with cells four times as wide, built when a
     * ring search first needs it: a query far from every point (a curve
     * distance from a badly placed part, say) then looks at a few wide cells instead of
     * hundreds of fine ones. It may be built twice by two threads at once,
     * which costs only the time.
     */
    private GridIndex wider() {
        GridIndex w = wider;
        if (w == null) {
            w = new GridIndex(points, 4 * cellSize, true);
            wider = w;
        }
        return w;
    }

    /**
     * A 2-d tree over the same points, for callers whose nearest queries may
     * lie far from every point (ICP, see Icp; the thesis's joint rotation),
     * built when first asked for; like {@link #wider()} two threads may both
     * build it. Its answers are the grid's, ties included. The grid's own
     * queries do not use it: most of them are near a point, where a few
     * cells answer faster than a descent of the tree.
     */
    public KdTree tree() {
        KdTree t = tree;
        if (t == null) {
            t = new KdTree(points);
            tree = t;
        }
        return t;
    }

    /** Calls {@code action} with every point within {@code radius} of (qx, qy), inclusive. */
    public void forEachWithin(double qx, double qy, double radius, IntConsumer action) {
        if (items.length == 0) {
            return;
        }
        if (coarse != null && radius > FINE_RINGS * cellSize) {
            coarse.forEachWithin(qx, qy, radius, action);
            return;
        }
        double r2 = radius * radius;
        int x0 = (int) Math.floor((qx - radius - originX) / cellSize);
        int x1 = (int) Math.floor((qx + radius - originX) / cellSize);
        int y0 = (int) Math.floor((qy - radius - originY) / cellSize);
        int y1 = (int) Math.floor((qy + radius - originY) / cellSize);
        x0 = Math.max(0, x0);
        y0 = Math.max(0, y0);
        x1 = Math.min(nx - 1, x1);
        y1 = Math.min(ny - 1, y1);
        if (x0 > x1) {
            return;
        }
        for (int gy = y0; gy <= y1; gy++) {
            if (cellStart != null) {
                int row = gy * nx;
                for (int s = cellStart[row + x0], end = cellStart[row + x1 + 1]; s < end; s++) {
                    double dx = slotX[s] - qx, dy = slotY[s] - qy;
                    if (dx * dx + dy * dy <= r2) {
                        action.accept(items[s]);
                    }
                }
                continue;
            }
            for (int gx = x0; gx <= x1; gx++) {
                long range = range(gx, gy);
                for (int s = (int) (range >>> 32), end = (int) range; s < end; s++) {
                    double dx = slotX[s] - qx, dy = slotY[s] - qy;
                    if (dx * dx + dy * dy <= r2) {
                        action.accept(items[s]);
                    }
                }
            }
        }
    }
}
