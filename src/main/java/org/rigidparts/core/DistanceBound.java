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
 * <p>Places outside the raster lie farther than the cap from every point,
 * so their bound is the cap itself. The cell grows with the extent so that
 * the raster never holds more than {@link #MAX_CELLS} cells; coarser cells
 * give weaker bounds, never wrong ones.
 */
public final class DistanceBound {
    /** Cells at most, a byte each. */
    static final int MAX_CELLS = 1 << 22;
    /** Bound levels: a cell holds floor(LEVELS * bound / cap^2), so its level never overstates the bound. */
    private static final int LEVELS = 255;
    /** Shrinks the level's bound a little, so that rounding in the product cannot lift it above the truth. */
    private static final double SAFETY = 1 - 1e-9;
    private static final double FLOAT_SAFETY = 1 - 1e-6;
    /** Relative margin around the cap inside which a cell gives no sure answer to {@link #within}. */
    private static final double MARGIN = 1e-6;
    /**
     * Cells are stored in tiles of 8 x 8, one tile to a 64-byte cache line: a
     * patch of places near one another reads a few lines, where rows of
     * cells would spread it over as many lines as it spans rows.
     */
    private static final int TILE_SHIFT = 3;

    private final double cap;
    private final double cap2;
    private final double originX;
    private final double originY;
    private final double inverseCell;
    private final int nx;
    private final int ny;
    private final int tilesX;
    private final double levelBound;
    private final byte[] level;
    /** Per cell: 1 when every place in it is within the cap of a point, 0 when none is, -1 when it depends. */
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
        originX = b[0] - margin;
        originY = b[1] - margin;
        inverseCell = 1 / side;
        nx = cells(w, side);
        ny = cells(h, side);
        tilesX = (nx + (1 << TILE_SHIFT) - 1) >> TILE_SHIFT;
        int tilesY = (ny + (1 << TILE_SHIFT) - 1) >> TILE_SHIFT;
        level = new byte[tilesX * tilesY << 2 * TILE_SHIFT];
        levelBound = cap2 / LEVELS * SAFETY;
        double halfDiagonal = side * Math.sqrt(0.5);
        // the nearest distance from each cell's centre, where it is below cap + halfDiagonal
        double reach = cap * (1 + 10 * MARGIN) + halfDiagonal;
        double reach2 = reach * reach;
        // floats, read back a little smaller (FLOAT_SAFETY) so that their rounding never overstates a distance
        float[] centre2 = new float[nx * ny];
        java.util.Arrays.fill(centre2, (float) reach2);
        int span = (int) Math.ceil(reach / side) + 1;
        for (int i = 0; i < points.size(); i++) {
            double px = points.x(i), py = points.y(i);
            int gx = (int) Math.floor((px - originX) * inverseCell), gy = (int) Math.floor((py - originY) * inverseCell);
            for (int y = Math.max(0, gy - span); y <= Math.min(ny - 1, gy + span); y++) {
                double dy = originY + (y + 0.5) * side - py;
                for (int x = Math.max(0, gx - span); x <= Math.min(nx - 1, gx + span); x++) {
                    double dx = originX + (x + 0.5) * side - px;
                    double d2 = dx * dx + dy * dy;
                    int c = y * nx + x;
                    if (d2 < centre2[c]) {
                        centre2[c] = (float) d2;
                    }
                }
            }
        }
        within = new byte[level.length];
        java.util.Arrays.fill(level, (byte) LEVELS); // the cells no point reaches
        // the margins keep a sure answer sure under the rounding of the floats and of a query's own sum
        double inside = cap * (1 - MARGIN), outside = cap * (1 + MARGIN);
        for (int y = 0; y < ny; y++) {
            for (int x = 0; x < nx; x++) {
                double d2 = centre2[y * nx + x] * FLOAT_SAFETY;
                if (d2 < reach2 * FLOAT_SAFETY) {
                    double centre = Math.sqrt(d2);
                    double lower = Math.max(0, centre - halfDiagonal);
                    int l = (int) Math.floor(LEVELS * Math.min(lower * lower / cap2, 1.0));
                    int c = slot(x, y);
                    level[c] = (byte) l;
                    // an upper bound from the rounded-down distance needs the margin in the other direction
                    double upper = Math.sqrt(centre2[y * nx + x] / FLOAT_SAFETY) + halfDiagonal;
                    within[c] = (byte) (upper <= inside ? 1 : lower >= outside ? 0 : -1);
                }
            }
        }
    }

    /** The distance at which the truncation sets in, px. */
    public double cap() {
        return cap;
    }

    private int slot(int x, int y) {
        int tile = (y >> TILE_SHIFT) * tilesX + (x >> TILE_SHIFT);
        int mask = (1 << TILE_SHIFT) - 1;
        return tile << 2 * TILE_SHIFT | (y & mask) << TILE_SHIFT | (x & mask);
    }

    private static int cells(double extent, double side) {
        return Math.max(1, (int) Math.ceil(extent / side));
    }

    /**
     * Whether some point lies within the cap of (x, y): 1 for surely, 0 for
     * surely not, -1 when only a query can tell (places near the cap's
     * distance from the nearest point).
     */
    public int within(double x, double y) {
        double fx = (x - originX) * inverseCell, fy = (y - originY) * inverseCell;
        if (!(fx >= 0 && fy >= 0 && fx < nx && fy < ny)) {
            return fx == fx && fy == fy ? 0 : -1; // beyond the margin; NaN is for the query to judge
        }
        return within[slot((int) fx, (int) fy)];
    }

    /** A lower bound on min(d^2, cap^2), d the distance from (x, y) to the nearest point. */
    public double at(double x, double y) {
        double fx = (x - originX) * inverseCell, fy = (y - originY) * inverseCell;
        if (!(fx >= 0 && fy >= 0 && fx < nx && fy < ny)) {
            return LEVELS * levelBound; // beyond the margin, or NaN
        }
        return (level[slot((int) fx, (int) fy)] & 0xff) * levelBound;
    }
}
