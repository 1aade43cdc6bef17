package org.rigidparts.generate;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.EnumSet;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** The fuzz campaign's stacks: one per seed and index, every kind, pixels on their canvas. */
class FuzzCasesTest {
    @Test
    void aSeedAndAnIndexAlwaysGiveTheSameStack() {
        for (int k = 0; k < 20; k++) {
            FuzzCase a = FuzzCases.draw(3, k), b = FuzzCases.draw(3, k);
            assertEquals(a.name(), b.name());
            for (int s = 0; s < a.sliceCount(); s++) {
                assertArrayEquals(a.points(s), b.points(s), a.name());
            }
        }
    }

    @Test
    void threeHundredStacksHoldEveryKindTypeAndWidthWithEveryPixelOnTheCanvas() {
        Set<FuzzCase.Kind> kinds = EnumSet.noneOf(FuzzCase.Kind.class);
        Set<FuzzCase.PixelType> types = EnumSet.noneOf(FuzzCase.PixelType.class);
        int tiny = 0, huge = 0, thick = 0;
        for (int k = 0; k < 300; k++) {
            FuzzCase c = FuzzCases.draw(1, k);
            kinds.add(c.kind());
            types.add(c.type());
            assertTrue(c.width() >= 12 && c.width() <= 9000 && c.height() >= 12 && c.height() <= 9000, c.name());
            tiny += Math.min(c.width(), c.height()) < 40 ? 1 : 0;
            huge += Math.max(c.width(), c.height()) >= 2000 ? 1 : 0;
            thick += c.name().contains("-1px-") ? 0 : 1;
            assertEquals(c.kind() == FuzzCase.Kind.SLICE_COUNT ? 1 : 0, c.sliceCount() == 2 ? 0 : 1, c.name());
            for (int s = 0; s < c.sliceCount(); s++) {
                int[] p = c.points(s);
                for (int i = 0; i < p.length; i += 2) {
                    assertTrue(p[i] >= 0 && p[i] < c.width() && p[i + 1] >= 0 && p[i + 1] < c.height(), c.name());
                }
            }
        }
        assertEquals(EnumSet.allOf(FuzzCase.Kind.class), kinds);
        assertEquals(EnumSet.allOf(FuzzCase.PixelType.class), types);
        assertTrue(tiny > 10 && huge > 5 && thick > 30, tiny + " tiny, " + huge + " huge, " + thick + " thick");
    }

    @Test
    void aThickLineCoversItsSquareOncePerPixel() {
        int[] grown = FuzzCases.thickened(new int[] {5, 5, 6, 5}, 3, 20, 20);
        // two 3 x 3 squares one pixel apart share six pixels
        assertEquals(2 * (9 + 9 - 6), grown.length);
        int[] corner = FuzzCases.thickened(new int[] {0, 0}, 4, 20, 20);
        assertArrayEquals(new int[] {0, 0, 1, 0, 2, 0, 0, 1, 1, 1, 2, 1, 0, 2, 1, 2, 2, 2}, corner);
    }

    @Test
    void aRandomModelStaysWithinItsReachInAnyPose() {
        Random rng = new Random(11);
        for (int k = 0; k < 30; k++) {
            ArticulatedModel m = RandomModels.draw(rng, 10);
            double reach = RandomModels.reach(m);
            int side = 2 * (int) Math.ceil(reach) + 3, c = side / 2;
            double[] joints = new double[m.partCount()];
            for (int i = 1; i < joints.length; i++) {
                joints[i] = -150 + 300 * rng.nextDouble();
            }
            int[] owner = new HullRenderer(side, side).paint(m, new Pose(c, c, 360 * rng.nextDouble(), joints));
            for (int y = 0; y < side; y++) {
                for (int x = 0; x < side; x++) {
                    if (owner[y * side + x] != 0) {
                        assertTrue(Math.hypot(x - c, y - c) <= reach + 1, m.name() + " reaches past " + reach);
                    }
                }
            }
        }
    }
}
