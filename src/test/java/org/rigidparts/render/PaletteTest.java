package org.rigidparts.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.Joint;

class PaletteTest {
    /** Pairs of Sharma, Wu and Dalal's CIEDE2000 test data, with their published differences. */
    @Test
    void ciede2000AgreesWithThePublishedTestPairs() {
        double[][] pairs = {
            {50, 2.6772, -79.7751, 50, 0, -82.7485, 2.0425},
            {50, 3.1571, -77.2803, 50, 0, -82.7485, 2.8615},
            {50, 0, 0, 50, -1, 2, 2.3669},
            {50, 2.5, 0, 73, 25, -18, 27.1492},
            {50, 2.5, 0, 61, -5, 29, 22.8977},
            {50, 2.5, 0, 56, -27, -3, 31.9030},
            {50, 2.5, 0, 58, 24, 15, 19.4535},
        };
        for (double[] p : pairs) {
            double d = Cielab.deltaE2000(new double[] {p[0], p[1], p[2]}, new double[] {p[3], p[4], p[5]});
            assertEquals(p[6], d, 1e-4);
        }
        double[] white = Cielab.lab(0xFFFFFF);
        assertEquals(100, white[0], 1e-3);
        assertEquals(0, white[1], 1e-3);
    }

    @Test
    void thirtyTwoColoursAllFarApartAndVisibleOnWhite() {
        assertTrue(Palette.SIZE >= 24);
        double closest = Double.POSITIVE_INFINITY;
        for (int i = 1; i <= Palette.SIZE; i++) {
            for (int j = 1; j < i; j++) {
                closest = Math.min(closest, Cielab.distance(Palette.rgb(i), Palette.rgb(j)));
            }
            assertTrue(Cielab.distance(Palette.rgb(i), 0xFFFFFF) > 20, "colour " + i + " on white");
            assertTrue(Cielab.distance(Palette.rgb(i), Palette.UNASSIGNED) > 15, "colour " + i + " against grey");
        }
        // the pairs the old palette let look alike were about 10 apart (#228833 and #117733: 9.6)
        assertTrue(closest > 15, "closest pair " + closest);
        assertTrue(Cielab.distance(0x228833, 0x117733) < 12);
        assertEquals(Palette.rgb(1), Palette.rgb(Palette.SIZE + 1));
    }

    @Test
    void partsThatShareAJointGetFarApartColoursAndNoTwoPartsTheSame() {
        // a body (1) with twelve limbs, each with a second link: 25 parts
        List<Joint> joints = new ArrayList<>();
        int id = 1;
        for (int limb = 0; limb < 12; limb++) {
            joints.add(new Joint(id++, 1, 2 + limb, 0, 0, 0, 0));
            joints.add(new Joint(id++, 2 + limb, 14 + limb, 0, 0, 0, 0));
        }
        PartColours colours = PartColours.of(25, joints);
        for (Joint j : joints) {
            assertTrue(Cielab.distance(colours.rgb(j.partA()), colours.rgb(j.partB())) > 15, "joint " + j.id());
        }
        for (int a = 1; a <= 25; a++) {
            for (int b = 1; b < a; b++) {
                assertNotEquals(colours.rgb(a), colours.rgb(b), "parts " + a + " and " + b);
            }
        }
        assertEquals(Palette.UNASSIGNED, colours.rgb(0));
    }
}
