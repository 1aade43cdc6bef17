package org.rigidparts.core;

/**
 * A raster of lower bounds on the truncated squared distance
 * min(d^2, cap^2) from a place to the nearest of some points. A cell stores
 * the bound for every place inside it: the distance from the cell's centre
 * to the nearest point, less half the cell's diagonal (the triangle
 * inequality), squared. One array read then tells that a place is at least
 * so far from every point, where a nearest-point query looks at several
 * cells of a grid; a sum of such bounds that already exceeds a budget
 * rejects a hypothesis without a single query, and the exact sum of the
 * ones that pass is the same as without the raster.
 *
 * <p>Cells are kept in tiles of 8 x 8, one tile to a 64-byte cache line, and
 * only the tiles within reach of a point are stored: a hull is a thin curve,
 * so most of its bounding box is far from every point and shares one answer.
 * Places outside the raster lie farther than the cap from every point too.
 * The cell grows with the extent so that the tile table never holds more
 * than {@link #MAX_CELLS} cells' worth; coarser cells give weaker bounds,
 * never wrong ones.
 */
public final class DistanceBound {
    /** Cells of the bounding box at most. */
    static final int MAX_CELLS = 1 << 24;
    /** Bound levels: a cell holds floor(LEVELS * bound / cap^2), so its level never overstates the bound. */
    private static final int LEVELS = 255;
    /** Shrinks the level's bound a little, so that rounding in the product cannot lift it above the truth. */
    private static final double SAFETY = 1 - 1e-9;
    /** Distances are gathered as floats, read back this much smaller or larger to stay on the safe side. */
    static final double FLOAT_SAFETY = 1 - 1e-6;
    /** Relative margin around the cap inside which a cell gives no sure answer to {@link #within}. */
    private static final double MARGIN = 1e-6;
    private static final int TILE_SHIFT = 3;
    private static final int TILE_MASK = (1 << TILE_SHIFT) - 1;
    private static final int TILE_CELLS = 1 << 2 * TILE_SHIFT;
    /** Cells of the far border on each side: one tile. */
    private static final int BORDER = 1 << TILE_SHIFT;

    private final double cap;
    private final double cap2;
    private final double originX;
    private final double originY;
    private final double inverseCell;
    private final int nx;
    private final int ny;
    private final int tilesX;
    private final double levelBound;
    /**
     * Per tile of the box, its place among the stored tiles; 0, a tile of
     * its own that holds the answers of a place far from every point, when
     * no point is within reach of it. A lookup then reads a cell whether or
     * not its tile is stored, with no branch that a hypothesis landing now
     * near and now far from the points would mispredict.
     */
    private final int[] tileOf;
    /** Per cell of the stored tiles: the bound's level. */
    private final byte[] level;
    /** Per cell of the stored tiles: 1 when every place in it is within the cap of a point, 0 when none is, -1 when it depends. */
    private final byte[] within;

    /**
     * @param points the points distances are measured to
     * @param cap the distance at which the truncation sets in, px
     * @param cell the wished cell side, px (grown when the extent needs it)
     */
    public DistanceBound(PointSet points, double cap, double cell) {
        if (!(cap > 0) || !(cell > 0)) {
            throw new IllegalArgumentException("cap and cell must be positive: " + cap + ", " + cell);
        }
        this.cap = cap;
        cap2 = cap * cap;
        double[] b = points.size() == 0 ? new double[] {0, 0, 0, 0} : points.bounds();
        // a margin of the cap plus a cell: beyond it no place is within the cap of a point
        double margin = cap + cell;
        double w = b[2] - b[0] + 2 * margin, h = b[3] - b[1] + 2 * margin;
        double side = Math.max(cell, Math.sqrt(w * h / MAX_CELLS));
        while (cells(w, side) * (long) cells(h, side) > MAX_CELLS) {
            side *= 1.1;
        }
        // a border of one tile on every side: a lookup beyond the raster clamps onto its outermost
        // cells, which lie beyond the reach of every point (below) and hold the far answer
        originX = b[0] - margin - BORDER * side;
        originY = b[1] - margin - BORDER * side;
        inverseCell = 1 / side;
        nx = cells(w, side) + 2 * BORDER;
        ny = cells(h, side) + 2 * BORDER;
        tilesX = (nx + TILE_MASK) >> TILE_SHIFT;
        int tilesY = (ny + TILE_MASK) >> TILE_SHIFT;
        levelBound = cap2 / LEVELS * SAFETY;
        double halfDiagonal = side * Math.sqrt(0.5);
        // cells whose centre lies within this reach of a point get their own bound; the margin
        // keeps every cell left out surely beyond the cap
        double reach = cap * (1 + 10 * MARGIN) + halfDiagonal;
        double reach2 = reach * reach;
        int span = (int) Math.ceil(reach / side) + 1;
        tileOf = new int[tilesX * tilesY];
        int stored = 1; // tile 0 is the far tile
        int n = points.size();
        int[] gx = new int[n], gy = new int[n];
        for (int i = 0; i < n; i++) {
            gx[i] = (int) Math.floor((points.x(i) - originX) * inverseCell);
            gy[i] = (int) Math.floor((points.y(i) - originY) * inverseCell);
            int tx0 = Math.max(0, gx[i] - span) >> TILE_SHIFT, tx1 = Math.min(nx - 1, gx[i] + span) >> TILE_SHIFT;
            int ty0 = Math.max(0, gy[i] - span) >> TILE_SHIFT, ty1 = Math.min(ny - 1, gy[i] + span) >> TILE_SHIFT;
            for (int ty = ty0; ty <= ty1; ty++) {
                for (int tx = tx0; tx <= tx1; tx++) {
                    if (tileOf[ty * tilesX + tx] == 0) {
                        tileOf[ty * tilesX + tx] = stored++;
                    }
                }
            }
        }
        // the nearest squared distance from each stored cell's centre, up to the reach
        int cells = stored * TILE_CELLS;
        float[] centre2 = scratch(cells);
        java.util.Arrays.fill(centre2, 0, cells, (float) reach2);
        // the cell centres' coordinates, the same numbers as computed cell by cell
        double[] centreX = new double[nx];
        for (int x = 0; x < nx; x++) {
            centreX[x] = originX + (x + 0.5) * side;
        }
        for (int i = 0; i < n; i++) {
            double px = points.x(i), py = points.y(i);
            for (int y = Math.max(0, gy[i] - span); y <= Math.min(ny - 1, gy[i] + span); y++) {
                double dy = originY + (y + 0.5) * side - py;
                // only the row's cells whose centre may lie within the reach: a centre farther
                // away keeps the reach it starts at either way; a cell to spare on each side
                // absorbs the rounding
                double half = Math.sqrt(Math.max(0, reach2 - dy * dy)) * inverseCell;
                double centre = (px - originX) * inverseCell - 0.5;
                int xa = Math.max(Math.max(0, gx[i] - span), (int) Math.floor(centre - half) - 1);
                int xb = Math.min(Math.min(nx - 1, gx[i] + span), (int) Math.ceil(centre + half) + 1);
                for (int x = xa; x <= xb; x++) {
                    double dx = centreX[x] - px;
                    double d2 = dx * dx + dy * dy;
                    int c = slot(x, y);
                    if (d2 < centre2[c]) {
                        centre2[c] = (float) d2;
                    }
                }
            }
        }
        level = new byte[cells];
        within = new byte[cells];
        java.util.Arrays.fill(level, (byte) LEVELS);
        // the margins keep a sure answer sure under the rounding of the floats and of a query's own sum
        double inside = cap * (1 - MARGIN), outside = cap * (1 + MARGIN);
        // "surely within" is upper = sqrt(centre2 / FLOAT_SAFETY) + halfDiagonal <= inside, tested
        // on the squares with no second root: the margins dwarf the roundings either way
        double sureInside2 = inside > halfDiagonal ? (inside - halfDiagonal) * (inside - halfDiagonal) : -1;
        double stored2 = reach2 * FLOAT_SAFETY;
        float sureInside = largestFloatAtMost(sureInside2);
        for (int c = 0; c < cells; c++) {
            float f = centre2[c];
            double d2 = f * FLOAT_SAFETY;
            if (d2 < stored2) {
                double root = Math.sqrt(d2);
                double lower = root > halfDiagonal ? root - halfDiagonal : 0;
                double share = lower * lower / cap2;
                // the cast truncates, which is the floor of a number that is never negative
                level[c] = (byte) (int) (LEVELS * (share < 1.0 ? share : 1.0));
                within[c] = (byte) (f <= sureInside ? 1 : lower >= outside ? 0 : -1);
            }
        }
    }

    /**
     * The largest float f whose {@code f / FLOAT_SAFETY} is at most
     * {@code limit} (-infinity when no float from 0 up is): the quotient
     * grows with f, so {@code f <= } this float is the same test as the
     * quotient's, with no division per cell.
     */
    static float largestFloatAtMost(double limit) {
        if (!(0 / FLOAT_SAFETY <= limit)) {
            return Float.NEGATIVE_INFINITY;
        }
        float f = (float) Math.min(Float.MAX_VALUE, limit * FLOAT_SAFETY);
        while (f < Float.MAX_VALUE && Math.nextUp(f) / FLOAT_SAFETY <= limit) {
            f = Math.nextUp(f);
        }
        while (f / FLOAT_SAFETY > limit) {
            f = Math.nextDown(f);
        }
        return f;
    }

    /**
     * A buffer of at least n floats, this thread's own: a fresh one per
     * raster was cold memory to write through. Rasters of more cells than
     * {@link #KEPT_SCRATCH} get a fresh one.
     */
    private static float[] scratch(int n) {
        if (n > KEPT_SCRATCH) {
            return new float[n];
        }
        float[] b = SCRATCH.get();
        if (b.length < n) {
            b = new float[Math.max(n, Math.min(KEPT_SCRATCH, 2 * b.length))];
            SCRATCH.set(b);
        }
        return b;
    }

    /** Floats a thread keeps for {@link #scratch}: 4 MB. */
    static final int KEPT_SCRATCH = 1 << 20;

    private static final ThreadLocal<float[]> SCRATCH = ThreadLocal.withInitial(() -> new float[0]);

    /** The distance at which the truncation sets in, px. */
    public double cap() {
        return cap;
    }

    /** The stored cell (x, y), a cell of the far tile when no point is within reach of it. */
    private int slot(int x, int y) {
        int t = tileOf[(y >> TILE_SHIFT) * tilesX + (x >> TILE_SHIFT)];
        return t << 2 * TILE_SHIFT | (y & TILE_MASK) << TILE_SHIFT | (x & TILE_MASK);
    }

    private static int cells(double extent, double side) {
        return Math.max(1, (int) Math.ceil(extent / side));
    }

    /** The stored cell under (x, y) (see {@link #slot}); -1 beyond the raster, -2 for NaN. */
    private int cellAt(double x, double y) {
        double fx = (x - originX) * inverseCell, fy = (y - originY) * inverseCell;
        if (!(fx >= 0 && fy >= 0 && fx < nx && fy < ny)) {
            return fx == fx && fy == fy ? -1 : -2;
        }
        return slot((int) fx, (int) fy);
    }

    /**
     * Whether some point lies within the cap of (x, y): 1 for surely, 0 for
     * surely not, -1 when only a query can tell (places near the cap's
     * distance from the nearest point, and NaN).
     */
    public int within(double x, double y) {
        int c = cellAt(x, y);
        return c >= 0 ? within[c] : c == -1 ? 0 : -1;
    }

    /** A lower bound on min(d^2, cap^2), d the distance from (x, y) to the nearest point. */
    public double at(double x, double y) {
        // Beyond the raster, a place clamps onto the border's outermost cells, which hold the far
        // answer; so does NaN, which the cast makes 0. A fifth of the lookups of the patch hypotheses
        // land beyond, too many for a branch that predicts well.
        int cx = Math.min(nx - 1, Math.max(0, (int) ((x - originX) * inverseCell)));
        int cy = Math.min(ny - 1, Math.max(0, (int) ((y - originY) * inverseCell)));
        return (level[slot(cx, cy)] & 0xff) * levelBound;
    }
}
