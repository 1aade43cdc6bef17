package org.rigidparts.core;

/**
 * The hull points of an object mask. Lines are kept as they are drawn; a
 * filled region (a silhouette, a thresholded photo, a mask) gives its
 * boundary: the object pixels with a 4-neighbour outside the object, the
 * image's border counting as outside. A region is filled where it holds a
 * disc of radius {@code sqrt(CORE)}, 5.7 px, which no stroke up to
 * {@link #WIDEST_LINE} wide holds, nor the crossing of two strokes up to 8 px;
 * its pixels are those within that radius of such discs' centres, so a thin
 * limb on a filled body stays a line.
 */
public final class HullPixels {
    /** Widest stroke, px, read as a line: hand tracings and drawn outlines are a few px wide. */
    public static final int WIDEST_LINE = 10;
    /**
     * Squared depth, px, of a filled region's core: a stroke w px wide is at
     * most (w/2 + 1)^2 deep, 36 for 11 px; where two 8 px strokes cross,
     * 4^2 + 4^2.
     */
    private static final int CORE = 33;
    /** Reach of a filled region from its core, squared px: a straight boundary lies 5 px from it. */
    private static final int REACH = CORE;

    private final boolean[] hull;
    private final int objectPixels;
    private final int filledPixels;
    private final int hullPixels;

    private HullPixels(boolean[] hull, int objectPixels, int filledPixels, int hullPixels) {
        this.hull = hull;
        this.objectPixels = objectPixels;
        this.filledPixels = filledPixels;
        this.hullPixels = hullPixels;
    }

    /**
     * The hull of the object pixels of a {@code width} x {@code height} grid,
     * row by row. The distance transforms run on the object's bounding box
     * only, and not at all when no pixel lies deep enough for a core: a
     * small object, or lines, on a large canvas cost one pass over it.
     */
    public static HullPixels of(boolean[] object, int width, int height) {
        int minX = width, minY = height, maxX = -1, maxY = -1, objects = 0;
        for (int y = 0, i = 0; y < height; y++) {
            for (int x = 0; x < width; x++, i++) {
                if (object[i]) {
                    objects++;
                    minX = Math.min(minX, x);
                    maxX = Math.max(maxX, x);
                    minY = Math.min(minY, y);
                    maxY = Math.max(maxY, y);
                }
            }
        }
        boolean[] hull = object.clone();
        if (objects == 0) {
            return new HullPixels(hull, 0, 0, 0);
        }
        // everything outside the box is background, as the border is to the distance transform
        int w = maxX - minX + 1, h = maxY - minY + 1;
        boolean[] box = new boolean[w * h];
        for (int y = 0; y < h; y++) {
            System.arraycopy(object, (minY + y) * width + minX, box, y * w, w);
        }
        if (!deeperThanLines(box, w, h)) {
            return new HullPixels(hull, objects, 0, objects);
        }
        int[] depth = DistanceTransform.squared(box, false, w, h, true);
        boolean[] core = new boolean[box.length];
        for (int i = 0; i < box.length; i++) {
            core[i] = depth[i] >= CORE;
        }
        int[] reach = DistanceTransform.squared(core, true, w, h, false);
        int filled = 0, kept = objects;
        for (int i = 0; i < box.length; i++) {
            if (box[i] && reach[i] <= REACH) {
                filled++;
                if (depth[i] > 1) {
                    hull[(minY + i / w) * width + minX + i % w] = false;
                    kept--;
                }
            }
        }
        return new HullPixels(hull, objects, filled, kept);
    }

    /**
     * Whether some pixel lies at least 5 steps deep by the chessboard
     * distance (two raster passes, capped): a core pixel, sqrt(CORE) =
     * 5.7 px deep, is at least 5.7 / sqrt(2) steps deep, so without one
     * there is no core.
     */
    private static boolean deeperThanLines(boolean[] box, int w, int h) {
        final int cap = 5;
        byte[] d = new byte[box.length];
        for (int y = 0, i = 0; y < h; y++) {
            for (int x = 0; x < w; x++, i++) {
                if (!box[i]) {
                    continue;
                }
                int m = cap;
                m = Math.min(m, y > 0 && x > 0 ? d[i - w - 1] : 0);
                m = Math.min(m, y > 0 ? d[i - w] : 0);
                m = Math.min(m, y > 0 && x < w - 1 ? d[i - w + 1] : 0);
                m = Math.min(m, x > 0 ? d[i - 1] : 0);
                d[i] = (byte) Math.min(cap, m + 1);
            }
        }
        for (int y = h - 1, i = box.length - 1; y >= 0; y--) {
            for (int x = w - 1; x >= 0; x--, i--) {
                if (!box[i]) {
                    continue;
                }
                int m = d[i] - 1;
                m = Math.min(m, y < h - 1 && x < w - 1 ? d[i + w + 1] : 0);
                m = Math.min(m, y < h - 1 ? d[i + w] : 0);
                m = Math.min(m, y < h - 1 && x > 0 ? d[i + w - 1] : 0);
                m = Math.min(m, x < w - 1 ? d[i + 1] : 0);
                d[i] = (byte) (m + 1);
                if (d[i] >= cap) {
                    return true;
                }
            }
        }
        return false;
    }

    /** Whether pixel {@code i} (row by row) is a hull point. */
    public boolean isHull(int i) {
        return hull[i];
    }

    /** Object pixels in the mask. */
    public int objectPixels() {
        return objectPixels;
    }

    /** Object pixels in filled regions; 0 when the mask is all lines. */
    public int filledPixels() {
        return filledPixels;
    }

    /** Hull points kept. */
    public int hullPixels() {
        return hullPixels;
    }

    /** The hull points, in raster order. */
    public PointSet points(int width) {
        return pixels(hull, width);
    }

    /** The set pixels of a mask of rows {@code width} long, as points in raster order. */
    public static PointSet pixels(boolean[] mask, int width) {
        int n = 0;
        for (boolean m : mask) {
            n += m ? 1 : 0;
        }
        double[] x = new double[n], y = new double[n];
        int k = 0;
        for (int i = 0; i < mask.length; i++) {
            if (mask[i]) {
                x[k] = i % width;
                y[k] = i / width;
                k++;
            }
        }
        return new PointSet(x, y);
    }
}
