package org.rigidparts.generate;

/**
 * One stack of the fuzz campaign, as pixels to set: its slices' point
 * pixels on a canvas, the pixel type to write them in and the polarity.
 * Plain data: the ImageJ adapter turns it into an image.
 */
public final class FuzzCase {
    /** What the stack tries. */
    public enum Kind {
        /** A random articulated object in two poses. */
        OBJECT,
        /** The same pose twice. */
        STILL,
        /** Pose 2 is the mirror image of pose 1. */
        MIRRORED,
        /** One part carried far from the rest in pose 2. */
        FAR_PART,
        /** Joints folded back, so that parts touch and overlap. */
        FOLDED,
        /** A single straight line, moved. */
        LINE,
        /** A few dots. */
        DOTS,
        /** Slice 2 has no point. */
        EMPTY_SLICE,
        /** Specks of noise and nothing else. */
        NOISE_ONLY,
        /** One slice or three, not two. */
        SLICE_COUNT,
        /** Light points on a dark ground, as pixels or through an inverting LUT. */
        INVERTED
    }

    /** How the pixels are stored. */
    public enum PixelType { GRAY8, GRAY16, RGB }

    private final String name;
    private final Kind kind;
    private final int width;
    private final int height;
    private final int[][] slices;
    private final PixelType type;
    private final boolean lightOnDark;
    private final boolean invertingLut;

    /**
     * @param slices per slice the point pixels as {x0, y0, x1, y1, ...}, all
     *        inside the canvas
     */
    FuzzCase(String name, Kind kind, int width, int height, int[][] slices, PixelType type, boolean lightOnDark,
            boolean invertingLut) {
        this.name = name;
        this.kind = kind;
        this.width = width;
        this.height = height;
        this.slices = slices;
        this.type = type;
        this.lightOnDark = lightOnDark;
        this.invertingLut = invertingLut;
    }

    public String name() {
        return name;
    }

    public Kind kind() {
        return kind;
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    public int sliceCount() {
        return slices.length;
    }

    /** The point pixels of slice {@code s} (0-based) as {x0, y0, x1, y1, ...}; do not change. */
    public int[] points(int s) {
        return slices[s];
    }

    public PixelType type() {
        return type;
    }

    /** Whether the points are lighter than the ground in the stored pixels. */
    public boolean lightOnDark() {
        return lightOnDark;
    }

    /** Whether the image shows its pixels through an inverting LUT (so light-on-dark pixels look dark on light). */
    public boolean invertingLut() {
        return invertingLut;
    }
}
