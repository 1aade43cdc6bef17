package org.rigidparts.imagej;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.ImagePlus;
import ij.ImageStack;
import ij.process.ByteProcessor;
import ij.process.ColorProcessor;
import ij.process.FloatProcessor;
import ij.process.ImageProcessor;
import ij.process.ShortProcessor;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.InputException;
import org.rigidparts.core.PointSet;

class ImagePointsTest {
    private static ImagePlus stack(ImageProcessor a, ImageProcessor b) {
        ImageStack s = new ImageStack(a.getWidth(), a.getHeight());
        s.addSlice(a);
        s.addSlice(b);
        return new ImagePlus("t", s);
    }

    private static ByteProcessor white(int w, int h) {
        ByteProcessor bp = new ByteProcessor(w, h);
        bp.setValue(255);
        bp.fill();
        return bp;
    }

    @Test
    void blackPixelsOf8BitSlicesArePointsInRasterOrder() {
        ByteProcessor a = white(10, 10), b = white(10, 10);
        a.set(3, 1, 0);
        a.set(2, 5, 0);
        a.set(7, 5, 100); // dark grey counts
        b.set(9, 9, 0);
        byte[] before = ((byte[]) a.getPixels()).clone();
        PointSet[] p = ImagePoints.fromStack(stack(a, b));
        assertArrayEquals(new double[] {3, 2, 7}, p[0].xs());
        assertArrayEquals(new double[] {1, 5, 5}, p[0].ys());
        assertEquals(1, p[1].size());
        assertArrayEquals(before, (byte[]) a.getPixels(), "the image must not change");
    }

    @Test
    void invertedLutSwapsBlackAndWhite() {
        ByteProcessor a = new ByteProcessor(4, 4), b = new ByteProcessor(4, 4);
        a.set(1, 1, 255);
        b.set(2, 2, 255);
        a.invertLut();
        b.invertLut();
        ImagePlus imp = stack(a, b);
        PointSet[] p = ImagePoints.fromStack(imp);
        assertEquals(1, p[0].size());
        assertEquals(1, p[0].x(0), 0);
        assertEquals(2, p[1].x(0), 0);
    }

    @Test
    void rgbAnd16BitLoad() {
        ColorProcessor a = new ColorProcessor(5, 5), b = new ColorProcessor(5, 5);
        a.setColor(java.awt.Color.WHITE);
        a.fill();
        b.setColor(java.awt.Color.WHITE);
        b.fill();
        a.set(1, 2, 0x000000);
        b.set(3, 3, 0x101010);
        b.set(4, 4, 0xFF0000); // red is brighter than mid-grey (luminance 76 < 128: dark)
        PointSet[] p = ImagePoints.fromStack(stack(a, b));
        assertEquals(1, p[0].size());
        assertEquals(2, p[1].size());
        ShortProcessor s1 = new ShortProcessor(4, 4), s2 = new ShortProcessor(4, 4);
        for (int i = 0; i < 16; i++) {
            s1.set(i, 1000);
            s2.set(i, 1000);
        }
        s1.set(0, 0);
        s2.set(5, 0);
        PointSet[] q = ImagePoints.fromStack(stack(s1, s2));
        assertEquals(1, q[0].size());
        assertEquals(1, q[1].x(0), 0);
    }

    @Test
    void badStacksAreRefusedWithOneSentence() {
        ByteProcessor a = white(6, 6);
        a.set(1, 1, 0);
        ImagePlus single = new ImagePlus("one", a);
        assertEquals("The image has 1 slice; exactly 2 (one per pose) are needed.",
                assertThrows(InputException.class, () -> ImagePoints.fromStack(single)).getMessage());
        ByteProcessor empty = white(6, 6);
        assertEquals("Slice 2 is empty: it has no black pixels.",
                assertThrows(InputException.class, () -> ImagePoints.fromStack(stack(a, empty))).getMessage());
        ByteProcessor black = new ByteProcessor(6, 6);
        assertEquals("Slice 2 is empty: every pixel has the same shade.",
                assertThrows(InputException.class, () -> ImagePoints.fromStack(stack(a, black))).getMessage());
        ImagePlus floats = stack(new FloatProcessor(3, 3), new FloatProcessor(3, 3));
        assertEquals("32-bit images are not supported; convert to 8-bit with black points on white.",
                assertThrows(InputException.class, () -> ImagePoints.fromStack(floats)).getMessage());
        assertEquals("No image is open.",
                assertThrows(InputException.class, () -> ImagePoints.fromStack(null)).getMessage());
    }

    private static ByteProcessor filledDisc(int w, int h, boolean whiteOnBlack) {
        ByteProcessor bp = white(w, h);
        if (whiteOnBlack) {
            bp.invert();
        }
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                if ((x - 30) * (x - 30) + (y - 25) * (y - 25) <= 18 * 18) {
                    bp.set(x, y, whiteOnBlack ? 255 : 0);
                }
            }
        }
        return bp;
    }

    @Test
    void aFilledSilhouetteGivesItsBoundaryAndSaysSo() {
        ByteProcessor a = filledDisc(60, 50, false), b = filledDisc(60, 50, false);
        b.set(55, 45, 0); // a speck is a line: kept
        ImagePoints.Reading r = ImagePoints.read(stack(a, b));
        PointSet p = r.poses()[0];
        for (int i = 0; i < p.size(); i++) {
            double d = Math.hypot(p.x(i) - 30, p.y(i) - 25);
            assertTrue(d > 16 && d <= 18, "a boundary pixel, not " + p.x(i) + "," + p.y(i));
        }
        assertTrue(p.size() > 90 && p.size() < 160, p.size() + " boundary points");
        assertEquals(p.size() + 1, r.poses()[1].size());
        assertEquals("filled", r.input().hullLabel());
        assertEquals("dark_on_light", r.input().polarityLabel());
        assertTrue(r.input().describe().startsWith("Input: dark object on a light background; slice 1: filled, "),
                r.input().describe());
    }

    @Test
    void whiteOnBlackReadsAsBlackOnWhite() {
        PointSet[] dark = ImagePoints.fromStack(stack(filledDisc(60, 50, false), filledDisc(60, 50, false)));
        ImagePoints.Reading light = ImagePoints.read(stack(filledDisc(60, 50, true), filledDisc(60, 50, true)));
        assertArrayEquals(dark[0].xs(), light.poses()[0].xs());
        assertArrayEquals(dark[1].ys(), light.poses()[1].ys());
        assertEquals("light_on_dark", light.input().polarityLabel());
        ByteProcessor a = new ByteProcessor(8, 8), b = new ByteProcessor(8, 8);
        a.set(3, 3, 255);
        b.set(4, 4, 255);
        PointSet[] p = ImagePoints.fromStack(stack(a, b));
        assertEquals(3, p[0].x(0), 0);
        assertEquals(1, p[1].size());
    }
}
