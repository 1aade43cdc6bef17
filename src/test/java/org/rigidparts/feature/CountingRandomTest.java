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

    @Test
    void aLongSkipJumpsToWhereAsManyDrawsWouldLeadTheGenerator() {
        Random plain = new Random(-3);
        long n = 1_000_003;
        for (long i = 0; i < n; i++) {
            plain.nextInt(1 << 30); // a power-of-two bound takes exactly one draw
        }
        IterativeSegmentation.CountingRandom jumped = new IterativeSegmentation.CountingRandom(-3);
        jumped.nextInt(5);
        jumped.skip(n - 1);
        assertEquals(n, jumped.draws());
        for (int i = 0; i < 10; i++) {
            assertEquals(plain.nextLong(), jumped.nextLong());
        }
    }
}
