package org.rigidparts.imagej;

import ij.ImagePlus;
import ij.ImageStack;
import ij.process.ByteProcessor;
import ij.process.ColorProcessor;
import ij.process.ImageProcessor;
import ij.process.ShortProcessor;
import org.rigidparts.generate.FuzzCase;

/** A fuzz case as the image a user would open: its pixel type, polarity and LUT. */
public final class FuzzImages {
    private FuzzImages() {
    }

    public static ImagePlus image(FuzzCase c) {
        ImageStack stack = new ImageStack(c.width(), c.height());
        for (int s = 0; s < c.sliceCount(); s++) {
            ImageProcessor ip = processor(c);
            int[] p = c.points(s);
            int point = c.lightOnDark() ? light(c) : dark(c);
            for (int k = 0; k < p.length; k += 2) {
                ip.set(p[k], p[k + 1], point);
            }
            if (c.invertingLut()) {
                ip.invertLut();
            }
            stack.addSlice("pose " + (s + 1), ip);
        }
        return new ImagePlus(c.name(), stack);
    }

    /** A processor filled with the ground: white, or black for light points. */
    private static ImageProcessor processor(FuzzCase c) {
        int w = c.width(), h = c.height();
        ImageProcessor ip = c.type() == FuzzCase.PixelType.GRAY8 ? new ByteProcessor(w, h)
                : c.type() == FuzzCase.PixelType.GRAY16 ? new ShortProcessor(w, h) : new ColorProcessor(w, h);
        ip.setValue(c.lightOnDark() ? dark(c) : light(c));
        ip.fill();
        return ip;
    }

    /** Dark pixels: black, or for 16-bit a low value well above 0, as cameras give. */
    private static int dark(FuzzCase c) {
        return c.type() == FuzzCase.PixelType.GRAY16 ? 900 : 0;
    }

    /** Light pixels: white, for 16-bit a 12-bit camera's white; RGB white. */
    private static int light(FuzzCase c) {
        return c.type() == FuzzCase.PixelType.GRAY8 ? 255 : c.type() == FuzzCase.PixelType.GRAY16 ? 4000 : 0xffffff;
    }
}
