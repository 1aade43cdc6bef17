package org.rigidparts.eval;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.Test;
import org.rigidparts.Method;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.generate.CaseGenerator;
import org.rigidparts.generate.CaseSpec;
import org.rigidparts.generate.Splits;
import org.rigidparts.imagej.CaseFiles;

/**
 * Eight filled silhouettes of the test split (every fifteenth of its 120
 * dense pairs drawn filled, with holes), read as a user's mask would be:
 * the default feature method's right pairs and mean accuracy, scored on
 * the boundary it reads, sit just under what was measured on them.
 */
class FilledSampleTest {
    /** Measured with evaluate on the files of the filled test split: 5 of these 8 right, mean accuracy 0.9166. */
    static final int RIGHT_FLOOR = 5;
    static final double ACCURACY_FLOOR = 0.916;

    @Test
    void theDefaultFeatureMethodOnEightFilledPairsOfTheTestSplit() throws Exception {
        List<CaseSpec> filled = Splits.filledCases(Splits.Split.TEST, Splits.DEFAULT_PAIRS);
        ExecutorService pool = Executors.newFixedThreadPool(Math.max(1, Runtime.getRuntime().availableProcessors()));
        List<Score> scores = new ArrayList<>();
        try {
            List<Future<Score>> pending = new ArrayList<>();
            for (int k = 0; k < filled.size(); k += 15) {
                CaseSpec spec = filled.get(k);
                pending.add(pool.submit(() -> {
                    CaseFiles c = CaseFiles.of(CaseGenerator.generate(spec));
                    return Benchmark.score(c.name(), c.points(1), c.points(2), c.truth(), Method.FEATURE,
                            SegmentationOptions.defaults());
                }));
            }
            for (Future<Score> f : pending) {
                scores.add(f.get());
            }
        } finally {
            pool.shutdown();
        }
        String table = Benchmark.table("feature", scores);
        assertTrue(scores.size() == 8, table);
        assertTrue(Benchmark.right(scores) >= RIGHT_FLOOR, table);
        assertTrue(Benchmark.mean(scores, false) >= ACCURACY_FLOOR, table);
    }
}
