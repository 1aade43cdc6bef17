package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

class DistanceTransformTest {
    private static int brute(boolean[] seed, int w, int h, boolean border, int x, int y) {
        long best = DistanceTransform.FAR;
        for (int sy = -1; sy <= h; sy++) {
            for (int sx = -1; sx <= w; sx++) {
                boolean outside = sx < 0 || sy < 0 || sx >= w || sy >= h;
                if (outside ? border : seed[sy * w + sx]) {
                    long dx = sx - x, dy = sy - y;
                    best = Math.min(best, dx * dx + dy * dy);
                }
            }
        }
        return (int) best;
    }

    @Test
    void agreesWithBruteForceOnRandomGridsWithAndWithoutTheBorder() {
        Random r = new Random(3);
        for (int t = 0; t < 60; t++) {
            int w = 1 + r.nextInt(17), h = 1 + r.nextInt(13);
            double share = t % 3 == 0 ? 0.02 : r.nextDouble() * 0.4;
            boolean[] seed = new boolean[w * h];
            for (int i = 0; i < seed.length; i++) {
                seed[i] = r.nextDouble() < share;
            }
            for (boolean border : new boolean[] {true, false}) {
                int[] d = DistanceTransform.squared(seed, true, w, h, border);
                for (int y = 0; y < h; y++) {
                    for (int x = 0; x < w; x++) {
                        assertEquals(brute(seed, w, h, border, x, y), d[y * w + x], "cell " + x + "," + y);
                    }
                }
            }
        }
    }

    @Test
    void aGridWithoutSeedsIsFarEverywhereAndFalseCellsCanBeTheSeeds() {
        boolean[] grid = {true, true, false, true};
        assertArrayEquals(new int[] {4, 1, 0, 1}, DistanceTransform.squared(grid, false, 4, 1, false));
        int[] d = DistanceTransform.squared(new boolean[12], true, 4, 3, false);
        for (int v : d) {
            assertEquals(DistanceTransform.FAR, v);
        }
    }
}
