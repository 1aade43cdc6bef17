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

    /** The hull of the object pixels of a {@code width} x {@code height} grid, row by row. */
    public static HullPixels of(boolean[] object, int width, int height) {
        int objects = 0;
        for (boolean o : object) {
            objects += o ? 1 : 0;
        }
        int[] depth = DistanceTransform.squared(object, false, width, height, true);
        boolean[] core = new boolean[object.length];
        boolean anyCore = false;
        for (int i = 0; i < object.length; i++) {
            core[i] = depth[i] >= CORE;
            anyCore |= core[i];
        }
        boolean[] hull = object.clone();
        int filled = 0, kept = objects;
        if (anyCore) {
            int[] reach = DistanceTransform.squared(core, true, width, height, false);
            for (int i = 0; i < object.length; i++) {
                if (object[i] && reach[i] <= REACH) {
                    filled++;
                    if (depth[i] > 1) {
                        hull[i] = false;
                        kept--;
                    }
                }
            }
        }
        return new HullPixels(hull, objects, filled, kept);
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
