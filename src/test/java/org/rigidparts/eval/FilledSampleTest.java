package org.rigidparts.eval;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.rigidparts.generate.CaseSpec;
import org.rigidparts.generate.Splits;

/**
 * Eight filled silhouettes of the test split (every fifteenth of its 120
 * dense pairs drawn filled, with holes), read as a user's mask would be:
 * the default feature method's right pairs and mean accuracy, scored on
 * the boundary it reads, sit just under what was measured on them.
 */
class FilledSampleTest {
    /** Measured with evaluate on the files of the filled test split: 4 of these 8 right, mean accuracy 0.9028
     * (5 and 0.9316 before the generator's tools got handles of two lengths, which redrew test-078). */
    static final int RIGHT_FLOOR = 4;
    static final double ACCURACY_FLOOR = 0.902;

    @Test
    void theDefaultFeatureMethodOnEightFilledPairsOfTheTestSplit() throws Exception {
        List<CaseSpec> filled = Splits.filledCases(Splits.Split.TEST, Splits.DEFAULT_PAIRS), sample = new ArrayList<>();
        for (int k = 0; k < filled.size(); k += 15) {
            sample.add(filled.get(k));
        }
        List<Score> scores = SplitSampleTest.featureScores(sample);
        String table = Benchmark.table("feature", scores);
        assertTrue(scores.size() == 8, table);
        assertTrue(Benchmark.right(scores) >= RIGHT_FLOOR, table);
        assertTrue(Benchmark.mean(scores, false) >= ACCURACY_FLOOR, table);
    }
}
