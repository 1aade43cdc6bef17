package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

class CountingRandomTest {
    @Test
    void skippingADrawCountMovesTheGeneratorOnLikeThoseDraws() {
        IterativeSegmentation.CountingRandom a = new IterativeSegmentation.CountingRandom(7);
        Random plain = new Random(7);
        // a mix of calls that take one draw, two draws or a varying number (nextInt's rejection)
        for (int i = 0; i < 50; i++) {
            assertEquals(plain.nextInt(1000003), a.nextInt(1000003));
            assertEquals(plain.nextDouble(), a.nextDouble(), 0);
            assertEquals(plain.nextBoolean(), a.nextBoolean());
        }
        long used = a.draws();
        IterativeSegmentation.CountingRandom b = new IterativeSegmentation.CountingRandom(7);
        b.skip(used);
        assertEquals(used, b.draws());
        for (int i = 0; i < 20; i++) {
            int next = a.nextInt(1 << 30);
            assertEquals(next, b.nextInt(1 << 30));
            assertEquals(next, plain.nextInt(1 << 30));
        }
    }
}
