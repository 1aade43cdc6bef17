package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class HullPixelsTest {
    private static final int W = 120;
    private static final int H = 100;

    private static void disc(boolean[] m, double cx, double cy, double r, boolean value) {
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) {
                    m[y * W + x] = value;
                }
            }
        }
    }

    private static void bar(boolean[] m, int x0, int x1, int y0, int y1) {
        for (int y = y0; y <= y1; y++) {
            for (int x = x0; x <= x1; x++) {
                m[y * W + x] = true;
            }
        }
    }

    private static boolean outside(boolean[] m, int x, int y) {
        return x < 0 || y < 0 || x >= W || y >= H || !m[y * W + x];
    }

    /** Object pixels with a 4-neighbour outside, as the generator's dense hulls are drawn. */
    private static boolean boundary(boolean[] m, int i) {
        int x = i % W, y = i / W;
        return m[i] && (outside(m, x - 1, y) || outside(m, x + 1, y) || outside(m, x, y - 1) || outside(m, x, y + 1));
    }

    @Test
    void aFilledDiscWithAHoleGivesBothOfItsBoundariesAndNothingElse() {
        boolean[] m = new boolean[W * H];
        disc(m, 60, 50, 40, true);
        disc(m, 60, 50, 12, false);
        HullPixels hull = HullPixels.of(m, W, H);
        int boundaries = 0;
        for (int i = 0; i < m.length; i++) {
            assertEquals(boundary(m, i), hull.isHull(i), "pixel " + i % W + "," + i / W);
            boundaries += boundary(m, i) ? 1 : 0;
        }
        assertEquals(boundaries, hull.hullPixels());
        assertTrue(hull.filledPixels() > 0.99 * hull.objectPixels());
        assertEquals(boundaries, hull.points(W).size());
    }

    @Test
    void linesUpToTheWidestAreKeptWholeWhereTheyCrossToo() {
        for (int width = 1; width <= HullPixels.WIDEST_LINE; width++) {
            // two crossing bars: where they cross, a stroke is deeper than along it
            boolean[] m = new boolean[W * H];
            bar(m, 10, 100, 30, 30 + width - 1);
            if (width <= 8) {
                bar(m, 50, 50 + width - 1, 10, 90);
            }
            HullPixels hull = HullPixels.of(m, W, H);
            assertEquals(0, hull.filledPixels(), "width " + width);
            for (int i = 0; i < m.length; i++) {
                assertEquals(m[i], hull.isHull(i));
            }
        }
    }

    @Test
    void aThinLimbOnAFilledBodyStaysALine() {
        boolean[] m = new boolean[W * H];
        disc(m, 35, 50, 25, true);
        bar(m, 55, 115, 48, 50);
        HullPixels hull = HullPixels.of(m, W, H);
        for (int x = 70; x <= 115; x++) {
            for (int y = 48; y <= 50; y++) {
                assertTrue(hull.isHull(y * W + x), "limb pixel " + x + "," + y);
            }
        }
        assertFalse(hull.isHull(50 * W + 35), "the body's centre");
        assertTrue(hull.filledPixels() > 1500);
    }

    @Test
    void aSilhouetteCutByTheImageBorderIsClosedThere() {
        boolean[] m = new boolean[W * H];
        bar(m, 0, 40, 20, 60);
        HullPixels hull = HullPixels.of(m, W, H);
        assertTrue(hull.isHull(40 * W), "pixel on the image's left edge");
        assertFalse(hull.isHull(40 * W + 20));
        assertEquals(41 + 41 + 39 + 39, hull.hullPixels());
    }
}
