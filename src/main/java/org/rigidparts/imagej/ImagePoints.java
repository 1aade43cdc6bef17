package org.rigidparts.imagej;

import ij.ImagePlus;
import ij.ImageStack;
import ij.process.ImageProcessor;
import org.rigidparts.core.HullPixels;
import org.rigidparts.core.InputException;
import org.rigidparts.core.InputReading;
import org.rigidparts.core.PointSet;

/**
 * Adapter from an ImageJ stack to the two point sets of a pose pair. A pixel
 * is dark when darker than mid-grey as shown: luminance below 128 for 8-bit
 * and RGB (so anti-aliased or JPEG-stained tracings still load), below the
 * middle of the stack's value range for 16-bit, with an inverting LUT
 * swapping dark and light. The object is the shade the image border mostly
 * is not: dark hulls or silhouettes on white, or light ones on black. Lines
 * are kept as drawn and filled regions give their boundary
 * ({@link HullPixels}). The image is only read, never changed.
 */
public final class ImagePoints {
    private ImagePoints() {
    }

    /** The poses of a two-slice stack and how they were read. */
    public static final class Reading {
        private final PointSet[] poses;
        private final InputReading input;

        Reading(PointSet[] poses, InputReading input) {
            this.poses = poses;
            this.input = input;
        }

        /** The points of slice 1 and slice 2. */
        public PointSet[] poses() {
            return poses.clone();
        }

        public InputReading input() {
            return input;
        }
    }

    /** The points of slice 1 and slice 2 of a two-slice stack. */
    public static PointSet[] fromStack(ImagePlus imp) {
        return read(imp).poses;
    }

    /** The points of both slices of a two-slice stack, with how they were read. */
    public static Reading read(ImagePlus imp) {
        if (imp == null) {
            throw new InputException("No image is open.");
        }
        int n = imp.getStackSize();
        if (n != 2) {
            throw new InputException(String.format(
                    "The image has %d slice%s; exactly 2 (one per pose) are needed.", n, n == 1 ? "" : "s"));
        }
        if (imp.getType() == ImagePlus.GRAY32) {
            throw new InputException("32-bit images are not supported; convert to 8-bit with black points on white.");
        }
        ImageStack stack = imp.getStack();
        int w = imp.getWidth(), h = imp.getHeight();
        boolean[][] dark = {dark(imp, 1), dark(imp, 2)};
        boolean lightOnDark = mostlyDarkBorder(dark, w, h);
        PointSet[] poses = new PointSet[2];
        int[] objects = new int[2], filled = new int[2], kept = new int[2];
        for (int s = 0; s < 2; s++) {
            boolean[] object = dark[s];
            if (lightOnDark) {
                for (int i = 0; i < object.length; i++) {
                    object[i] = !object[i];
                }
            }
            HullPixels hull = HullPixels.of(object, w, h);
            if (hull.objectPixels() == 0 || hull.objectPixels() == w * h) {
                throw new InputException("Slice " + (s + 1) + " is empty: "
                        + (hull.objectPixels() == 0 ? "it has no " + (lightOnDark ? "white" : "black") + " pixels."
                                : "every pixel has the same shade."));
            }
            poses[s] = hull.points(w);
            objects[s] = hull.objectPixels();
            filled[s] = hull.filledPixels();
            kept[s] = hull.hullPixels();
        }
        boolean invertedLut = imp.isInvertedLut() || stack.getProcessor(1).isInvertedLut();
        return new Reading(poses, new InputReading(lightOnDark, invertedLut, objects, filled, kept));
    }

    /** Whether each pixel of one slice (1-based) is dark as shown. */
    private static boolean[] dark(ImagePlus imp, int slice) {
        int type = imp.getType();
        ImageStack stack = imp.getStack();
        ImageProcessor ip = stack.getProcessor(slice);
        boolean inverted = imp.isInvertedLut() || ip.isInvertedLut();
        double cut = 128;
        if (type == ImagePlus.GRAY16) {
            double[] range = range16(stack);
            if (range[0] == range[1]) {
                throw new InputException("Slice " + slice + " is empty: every pixel has the same value.");
            }
            cut = 0.5 * (range[0] + range[1]);
        }
        int n = ip.getPixelCount();
        boolean[] dark = new boolean[n];
        Object pixels = ip.getPixels();
        if (pixels instanceof byte[]) {
            byte[] b = (byte[]) pixels;
            for (int i = 0; i < n; i++) {
                dark[i] = inverted ? (b[i] & 0xff) >= cut : (b[i] & 0xff) < cut;
            }
        } else if (pixels instanceof short[]) {
            short[] v = (short[]) pixels;
            for (int i = 0; i < n; i++) {
                dark[i] = inverted ? (v[i] & 0xffff) >= cut : (v[i] & 0xffff) < cut;
            }
        } else {
            int[] rgb = (int[]) pixels;
            for (int i = 0; i < n; i++) {
                double v = luminance(rgb[i]);
                dark[i] = inverted ? v >= cut : v < cut;
            }
        }
        return dark;
    }

    /** Whether most pixels on the border of both slices are dark: then the object is light. */
    private static boolean mostlyDarkBorder(boolean[][] dark, int w, int h) {
        long darkCount = 0, all = 0;
        for (boolean[] d : dark) {
            for (int y = 0; y < h; y++) {
                int step = y == 0 || y == h - 1 ? 1 : Math.max(1, w - 1);
                for (int x = 0; x < w; x += step) {
                    all++;
                    darkCount += d[y * w + x] ? 1 : 0;
                }
            }
        }
        return 2 * darkCount > all;
    }

    private static double luminance(int c) {
        int r = (c >> 16) & 0xff, g = (c >> 8) & 0xff, b = c & 0xff;
        return 0.299 * r + 0.587 * g + 0.114 * b;
    }

    private static double[] range16(ImageStack stack) {
        double min = Double.POSITIVE_INFINITY, max = Double.NEGATIVE_INFINITY;
        for (int s = 1; s <= stack.getSize(); s++) {
            ImageProcessor ip = stack.getProcessor(s);
            for (int i = 0; i < ip.getPixelCount(); i++) {
                int v = ip.get(i);
                min = Math.min(min, v);
                max = Math.max(max, v);
            }
        }
        return new double[] {min, max};
    }
}
