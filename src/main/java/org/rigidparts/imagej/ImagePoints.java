package org.rigidparts.imagej;

import ij.ImagePlus;
import ij.ImageStack;
import ij.process.ImageProcessor;
import org.rigidparts.core.InputException;
import org.rigidparts.core.PointSet;

/**
 * Adapter from an ImageJ stack to the two point sets of a pose pair. A point
 * is a black pixel: darker than mid-grey for 8-bit and RGB (luminance below
 * 128, so anti-aliased or JPEG-stained tracings still load), below the middle
 * of the stack's value range for 16-bit. An inverted LUT swaps black and white.
 * The image is only read, never changed.
 */
public final class ImagePoints {
    /** A slice with more than this share of point pixels is not a hull on white. */
    static final double MAX_POINT_SHARE = 0.5;

    private ImagePoints() {
    }

    /** The points of slice 1 and slice 2 of a two-slice stack. */
    public static PointSet[] fromStack(ImagePlus imp) {
        if (imp == null) {
            throw new InputException("No image is open.");
        }
        int n = imp.getStackSize();
        if (n != 2) {
            throw new InputException(String.format(
                    "The image has %d slice%s; exactly 2 (one per pose) are needed.", n, n == 1 ? "" : "s"));
        }
        return new PointSet[] {fromSlice(imp, 1), fromSlice(imp, 2)};
    }

    /** The points of one slice (1-based). */
    public static PointSet fromSlice(ImagePlus imp, int slice) {
        int type = imp.getType();
        if (type == ImagePlus.GRAY32) {
            throw new InputException("32-bit images are not supported; convert to 8-bit with black points on white.");
        }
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
        int w = ip.getWidth(), h = ip.getHeight();
        int count = 0;
        boolean[] black = new boolean[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                double v = value(ip, type, x, y);
                boolean dark = inverted ? v >= cut : v < cut;
                if (dark) {
                    black[y * w + x] = true;
                    count++;
                }
            }
        }
        if (count == 0) {
            throw new InputException("Slice " + slice + " is empty: it has no black pixels.");
        }
        if (count > MAX_POINT_SHARE * w * h) {
            throw new InputException(String.format(
                    "Slice %d is mostly black (%.0f%% of its pixels); expected black hull points on white.",
                    slice, 100.0 * count / (w * h)));
        }
        double[] px = new double[count], py = new double[count];
        int k = 0;
        for (int i = 0; i < black.length; i++) {
            if (black[i]) {
                px[k] = i % w;
                py[k] = i / w;
                k++;
            }
        }
        return new PointSet(px, py);
    }

    private static double value(ImageProcessor ip, int type, int x, int y) {
        if (type == ImagePlus.COLOR_RGB) {
            int c = ip.get(x, y);
            int r = (c >> 16) & 0xff, g = (c >> 8) & 0xff, b = c & 0xff;
            return 0.299 * r + 0.587 * g + 0.114 * b;
        }
        return ip.get(x, y);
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
