package org.rigidparts.generate;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** The sampling styles change a hull as their names say and keep every point's true part. */
class SamplingStyleTest {
    /** A 100 x 10 box's outline, the left half part 1, the right half part 2, in contour order. */
    private static RenderedPose box() {
        org.rigidparts.core.IntList x = new org.rigidparts.core.IntList(), y = new org.rigidparts.core.IntList();
        org.rigidparts.core.IntList t = new org.rigidparts.core.IntList();
        for (int i = 0; i < 100; i++) {
            x.add(10 + i);
            y.add(10);
            t.add(i < 50 ? 1 : 2);
        }
        for (int i = 99; i >= 0; i--) {
            x.add(10 + i);
            y.add(20);
            t.add(i < 50 ? 1 : 2);
        }
        return new RenderedPose(130, 40, x.toArray(), y.toArray(), t.toArray(), new double[0][], null);
    }

    @Test
    void thePlainStyleChangesNothing() {
        RenderedPose p = box();
        assertSame(p, SamplingStyle.PLAIN.apply(p, new Random(1)));
    }

    @Test
    void aWideLineCoversItsSquareAndKeepsTheTruePart() {
        RenderedPose wide = new SamplingStyle(1, false, 0, 3).apply(box(), new Random(1));
        // two rows of 100 points, each grown to three rows, and one column more at each end
        assertEquals(2 * 3 * 102, wide.size());
        for (int i = 0; i < wide.size(); i++) {
            // where two parts' squares meet, the lower label wins
            assertEquals(wide.x(i) <= 60 ? 1 : 2, wide.truth(i), "at " + wide.x(i));
        }
    }

    @Test
    void sparseKeepsItsShareAndGapsCutRunsOfTheContour() {
        RenderedPose sparse = new SamplingStyle(0.25, false, 0, 1).apply(box(), new Random(2));
        assertEquals(50, sparse.size(), 15);
        RenderedPose gapped = new SamplingStyle(1, false, 2, 1).apply(box(), new Random(3));
        int removed = 200 - gapped.size();
        assertTrue(removed >= SamplingStyle.GAP_MIN && removed <= 2 * SamplingStyle.GAP_MAX, "removed " + removed);
        RenderedPose wobbly = new SamplingStyle(1, true, 0, 1).apply(box(), new Random(4));
        int moved = 0;
        for (int i = 0; i < wobbly.size(); i++) {
            moved += wobbly.y(i) != 10 && wobbly.y(i) != 20 ? 1 : 0;
            assertTrue(Math.abs(wobbly.y(i) - 10) <= 1 || Math.abs(wobbly.y(i) - 20) <= 1);
        }
        assertTrue(moved > 60, "moved " + moved);
    }
}
