package org.rigidparts.generate;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** The benchmark holds what issue 5 asks of it. */
class BenchmarkCatalogTest {
    private final List<CaseSpec> cases = BenchmarkCatalog.cases();

    @Test
    void ninetyPairsOfSevenObjectsFifteenInEveryTierAndSampling() {
        assertEquals(90, cases.size(), "pairs");
        Set<String> objects = new HashSet<>();
        Map<String, Integer> cells = new HashMap<>();
        for (CaseSpec c : cases) {
            objects.add(c.model().name());
            String cell = BenchmarkCatalog.tierOf(c.name()) + "/" + c.sampling();
            cells.merge(cell, 1, Integer::sum);
        }
        assertEquals(new HashSet<>(java.util.Arrays.asList("puppet", "chain2", "chain3", "chain4", "star",
                "scissors", "animal")), objects);
        assertEquals(BenchmarkCatalog.Tier.values().length * 2, cells.size(), cells.toString()); // dense, traced
        // the puppet has three pairs per tier, each other object two, each drawn dense and traced
        for (int n : cells.values()) {
            assertEquals(3 + 6 * 2, n, cells.toString());
        }
    }

    @Test
    void everyJointMovesAtLeastTenDegreesAndStaysWithinItsLimits() {
        for (CaseSpec c : cases) {
            BenchmarkCatalog.Tier tier = BenchmarkCatalog.tierOf(c.name());
            for (int i = 1; i < c.model().partCount(); i++) {
                double change = Math.abs(c.pose2.jointDegrees(i) - c.pose1.jointDegrees(i));
                assertTrue(change >= BenchmarkCatalog.MIN_JOINT_CHANGE - 1e-9, c.name() + " joint " + i + ": " + change);
                assertTrue(change <= tier.maxJointChange + 1e-9, c.name() + " joint " + i + ": " + change);
                ArticulatedModel.PartSpec p = c.model().parts().get(i);
                for (Pose pose : new Pose[] {c.pose1, c.pose2}) {
                    assertTrue(pose.jointDegrees(i) >= p.minDegrees - 1e-9 && pose.jointDegrees(i) <= p.maxDegrees + 1e-9,
                            c.name() + " joint " + i + " out of its limits");
                }
            }
            double turn = Math.abs(c.pose2.rootDegrees - c.pose1.rootDegrees);
            assertTrue(turn <= tier.maxTurn + 1e-9, c.name() + " turned " + turn);
        }
    }

    @Test
    void partsTouchInEveryHardPair() {
        int hard = 0, touching = 0;
        for (CaseSpec c : cases) {
            if (BenchmarkCatalog.tierOf(c.name()) != BenchmarkCatalog.Tier.HARD || c.sampling() != Sampling.DENSE) {
                continue;
            }
            hard++;
            HullRenderer r = new HullRenderer(1000, 1000);
            if (BenchmarkCatalog.touching(c.model(), r.paint(c.model(), c.pose1), c.pose1)
                    || BenchmarkCatalog.touching(c.model(), r.paint(c.model(), c.pose2), c.pose2)) {
                touching++;
            }
            assertTrue(c.specks > 0, c.name() + " has no noise specks");
        }
        assertEquals(hard, touching, touching + " of " + hard + " hard pairs touch");
    }
}
