package org.rigidparts.generate;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** Every family draws objects of the make its name says, and the same ones from the same seed. */
class ObjectFamiliesTest {
    @Test
    void treesHaveOneToSixteenPartsOfEveryTopology() {
        Random rng = new Random(7);
        int most = 0, single = 0;
        java.util.Set<String> topologies = new java.util.HashSet<>();
        for (int k = 0; k < 300; k++) {
            ArticulatedModel m = ObjectFamilies.draw(ObjectFamilies.Family.ELLIPSES, rng);
            assertTrue(m.partCount() >= 1 && m.partCount() <= ObjectFamilies.MAX_PARTS, m.name());
            most = Math.max(most, m.partCount());
            single += m.partCount() == 1 ? 1 : 0;
            topologies.add(m.name().split("-")[1]);
        }
        assertTrue(most >= 12 && single > 0, "most " + most + ", single " + single);
        assertEquals(3, topologies.size(), topologies.toString());
    }

    @Test
    void toolsCrossAtAPivotInTheMiddleOfBothParts() {
        Random rng = new Random(8);
        for (int k = 0; k < 30; k++) {
            ArticulatedModel m = ObjectFamilies.draw(ObjectFamilies.Family.TOOLS, rng);
            assertTrue(m.partCount() == 2 || m.partCount() == 3, m.name());
            ArticulatedModel.PartSpec second = m.parts().get(1);
            assertEquals(0, second.parent);
            assertEquals(0, second.jointX, 0);
            assertEquals(0, second.jointY, 0);
            // each part reaches well beyond its pivot on both sides: a jaw and a handle, the second handle
            // shorter, so that the two parts are told apart
            double[][] reach = new double[2][2];
            for (int i = 0; i < 2; i++) {
                Polygon p = (Polygon) m.parts().get(i).shapes.get(0);
                for (int c = 0; c < p.corners(); c++) {
                    reach[i][0] = Math.min(reach[i][0], p.corner(c)[0]);
                    reach[i][1] = Math.max(reach[i][1], p.corner(c)[0]);
                }
                assertTrue(reach[i][0] < -30 && reach[i][1] > 35, m.name() + " part " + i + ": " + reach[i][0]
                        + " to " + reach[i][1]);
            }
            assertTrue(reach[0][0] < -50, m.name());
            double ratio = reach[1][0] / reach[0][0];
            assertTrue(ratio >= 0.6 - 1e-9 && ratio <= 0.8 + 1e-9, m.name() + ": handles " + ratio);
            assertEquals(reach[0][1], reach[1][1], 1e-9, m.name() + ": jaws");
        }
    }

    @Test
    void leggedBodiesHaveSixToTenLegsOnTheirBody() {
        Random rng = new Random(9);
        for (int k = 0; k < 30; k++) {
            ArticulatedModel m = ObjectFamilies.draw(ObjectFamilies.Family.LEGGED, rng);
            assertTrue(m.partCount() >= 7 && m.partCount() <= 11, m.name());
            for (int i = 1; i < m.partCount(); i++) {
                assertEquals(0, m.parts().get(i).parent, m.name());
            }
        }
    }

    @Test
    void theSameSeedDrawsTheSameObject() {
        for (ObjectFamilies.Family f : ObjectFamilies.Family.values()) {
            ArticulatedModel a = ObjectFamilies.draw(f, new Random(11)), b = ObjectFamilies.draw(f, new Random(11));
            assertEquals(a.name(), b.name());
            assertEquals(RandomModels.reach(a), RandomModels.reach(b), 0);
        }
    }
}
