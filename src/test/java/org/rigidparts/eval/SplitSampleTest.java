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
 * Thirty pairs of the test split (docs/benchmarks.md), drawn in memory:
 * every family three or four times, every tier ten times, each sampling.
 * The default feature method's right pairs and mean accuracy sit just under
 * what was measured on them; a change that loses one fails here.
 */
class SplitSampleTest {
    /** The sample: a pair from about every 39/30-th block of eight, the family in turn. */
    static int[] sample() {
        int[] idx = new int[30];
        for (int k = 0; k < idx.length; k++) {
            idx[k] = 8 * (k * 39 / 30) + k % 8;
        }
        return idx;
    }

    /** Measured with evaluate on the files of the test split: 19 of the 30 right, mean accuracy 0.8361
     * (0.8286 before the generator drew tools with handles of two lengths and redrew parts that move
     * alike, Splits.MIN_RELATIVE_MOTION). */
    static final int RIGHT_FLOOR = 19;
    static final double ACCURACY_FLOOR = 0.836;

    @Test
    void theDefaultFeatureMethodOnThirtyPairsOfTheTestSplit() throws Exception {
        List<CaseSpec> specs = new ArrayList<>();
        for (int i : sample()) {
            specs.add(Splits.spec(Splits.Split.TEST, i));
        }
        List<Score> scores = featureScores(specs);
        String table = Benchmark.table("feature", scores);
        assertTrue(Benchmark.right(scores) >= RIGHT_FLOOR, table);
        assertTrue(Benchmark.mean(scores, false) >= ACCURACY_FLOOR, table);
    }

    /** The default feature method's scores on generated pairs, as evaluate sees them from their files. */
    static List<Score> featureScores(List<CaseSpec> specs) throws Exception {
        ExecutorService pool = Executors.newFixedThreadPool(Math.max(1, Runtime.getRuntime().availableProcessors()));
        List<Score> scores = new ArrayList<>();
        try {
            List<Future<Score>> pending = new ArrayList<>();
            for (CaseSpec spec : specs) {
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
        return scores;
    }
}
