package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

class LengthsTest {
    /** Bit for bit, so that a stage using Lengths gives the same results as with Math.hypot. */
    private static void same(double dx, double dy) {
        assertEquals(Double.doubleToLongBits(Math.hypot(dx, dy)), Double.doubleToLongBits(Lengths.of(dx, dy)),
                () -> "offset " + dx + ", " + dy);
    }

    @Test
    void wholeOffsetsGiveHypotsNumber() {
        for (int x = -600; x <= 600; x++) {
            for (int y = 0; y <= 600; y++) {
                same(x, y);
            }
        }
        Random r = new Random(11);
        for (int k = 0; k < 1_000_000; k++) {
            same(r.nextInt(1 << 26) - (1 << 25), r.nextInt(1 << 26));
        }
    }

    @Test
    void otherOffsetsAreHypotsOwn() {
        Random r = new Random(12);
        for (int k = 0; k < 10_000; k++) {
            same(r.nextGaussian() * 50, r.nextGaussian() * 50);
        }
        same(1e30, 1e30);
        same(Double.NaN, 1);
        same(Double.POSITIVE_INFINITY, Double.NaN);
        same(-0.0, 0.0);
        same(1 << 26, 3);
    }
}
