package org.rigidparts.eval;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The tables of evaluate: the success line last, times, and split pairs summed up by family, tier and sampling. */
class BenchmarkTest {
    private static Score score(String name, double accuracy, int parts, int trueParts) {
        return new Score(name, accuracy, accuracy - 0.05, 0.9, parts, trueParts, 1.0, 100, 10, 1.0, Double.NaN);
    }

    private final List<Score> scores = Arrays.asList(
            score("test-000-rods-easy-dense", 0.95, 3, 3),
            score("test-001-tools-easy-traced-wobble", 0.99, 3, 2),
            score("test-002-rods-hard-sparse", 0.83, 2, 2),
            score("test-003-near-symmetric-hard-dense-2px", 0.91, 4, 4));

    @Test
    void theTableEndsWithTheSuccessLine() {
        String table = Benchmark.table("feature", scores);
        String[] lines = table.split("\n");
        assertEquals("success 2/4 (50.0 %)", lines[lines.length - 1]);
        assertTrue(table.contains("mean accuracy 0.920 (0.870 over all points"), table);
    }

    @Test
    void pricedEnergiesTellSearchMissesFromModelErrorsAmongTheWrongPairs() {
        List<Score> priced = Arrays.asList(
                score("a", 0.95, 3, 3).withEnergies(100, 100),
                score("b", 0.95, 4, 3).withEnergies(120, 110),
                score("c", 0.95, 2, 3).withEnergies(90, 130),
                score("d", 0.50, 3, 3).withEnergies(80, 95));
        assertEquals("energy audit of the 3 wrong pairs: the truth costs less than the answer on 1 (the search "
                + "stopped short), more on 2 (the energy prefers the wrong answer)\n", Benchmark.auditLine(priced));
        String[] lines = Benchmark.table("energy", priced).split("\n");
        assertEquals("success 1/4 (25.0 %)", lines[lines.length - 1], "the success line stays last");
        assertEquals("", Benchmark.auditLine(scores), "nothing priced, no line");
    }

    @Test
    void timedPairsGiveTheMedianTheNinetiethPercentileAndTheSlowest() {
        List<Score> timed = new java.util.ArrayList<>();
        for (int i = 1; i <= 10; i++) {
            timed.add(score("p" + i, 0.95, 3, 3).withMillis(100.0 * i));
        }
        timed.add(score("untimed", 0.95, 3, 3));
        assertEquals("time per pair: median 550 ms, 90th percentile 900 ms, most 1000 ms\n", Benchmark.timeLine(timed));
        String[] lines = Benchmark.table("energy", timed).split("\n");
        assertEquals("success 11/11 (100.0 %)", lines[lines.length - 1], "the success line stays last");
        assertEquals("", Benchmark.timeLine(scores), "nothing timed, no line");
    }

    @Test
    void splitPairsAreSummedUpPerFamilyTierAndSampling() {
        assertEquals("| family | right | mean accuracy | over all points |\n|---|---:|---:|---:|\n"
                + "| near-symmetric | 1/1 (100 %) | 0.910 | 0.860 |\n"
                + "| rods | 1/2 (50 %) | 0.890 | 0.840 |\n"
                + "| tools | 0/1 (0 %) | 0.990 | 0.940 |\n", Benchmark.groups(scores, 0));
        assertTrue(Benchmark.groups(scores, 1).contains("| hard | 1/2 (50 %) | 0.870 | 0.820 |"));
        assertTrue(Benchmark.groups(scores, 2).contains("| traced | 0/1 (0 %) | 0.990 | 0.940 |"));
        assertEquals("", Benchmark.groups(Arrays.asList(score("chain2-dense", 1, 2, 2)), 0));
    }
}
