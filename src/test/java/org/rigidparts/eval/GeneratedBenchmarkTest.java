package org.rigidparts.eval;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.rigidparts.Method;
import org.rigidparts.TestFiles;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.generate.BenchmarkCatalog;
import org.rigidparts.generate.BenchmarkCatalog.Tier;
import org.rigidparts.imagej.CaseFiles;

/**
 * The feature pipeline with default parameters on the generated benchmark of
 * {@code test-data/bench/} (docs/benchmarks.md). Runs are deterministic, so
 * the floors sit just under what was measured; a change that loses a case
 * fails here, one that wins cases should raise the floors.
 */
class GeneratedBenchmarkTest {
    /** Cases right (true part count and accuracy of at least 0.90) per tier, at least. */
    static final Map<Tier, Integer> RIGHT_FLOOR = new EnumMap<>(Tier.class);
    /** Mean accuracy per tier, at least. */
    static final Map<Tier, Double> ACCURACY_FLOOR = new EnumMap<>(Tier.class);

    static {
        // measured (docs/benchmarks.md): easy 25/30, 0.9656; medium 26/30, 0.9726; hard 26/30, 0.9761.
        // Keeping what the object encloses (NoiseFilter) took 4 right pairs off these 81, whose counts
        // chose the cascade's constants; it left tune's 312 hull pairs at 133 and won 5 of its 120 filled
        RIGHT_FLOOR.put(Tier.EASY, 25);
        RIGHT_FLOOR.put(Tier.MEDIUM, 26);
        RIGHT_FLOOR.put(Tier.HARD, 26);
        ACCURACY_FLOOR.put(Tier.EASY, 0.965);
        ACCURACY_FLOOR.put(Tier.MEDIUM, 0.972);
        ACCURACY_FLOOR.put(Tier.HARD, 0.976);
    }

    private static List<Score> scores;

    @BeforeAll
    static void runBenchmark() throws InterruptedException, ExecutionException {
        List<File> files = CaseFiles.casesIn(new File(TestFiles.testData(), "bench"));
        ExecutorService pool = Executors.newFixedThreadPool(Math.max(1, Runtime.getRuntime().availableProcessors()));
        try {
            List<Future<Score>> pending = new ArrayList<>();
            for (File f : files) {
                pending.add(pool.submit(() -> {
                    CaseFiles c = CaseFiles.read(f);
                    return Benchmark.score(c.name(), c.points(1), c.points(2), c.truth(), Method.FEATURE,
                            SegmentationOptions.defaults());
                }));
            }
            scores = new ArrayList<>();
            for (Future<Score> p : pending) {
                scores.add(p.get());
            }
        } finally {
            pool.shutdown();
        }
    }

    @Test
    void jointsOfTheRightCasesAreWithinOneAndAHalfSpacings() {
        java.util.List<Double> errors = new ArrayList<>();
        for (Score s : scores) {
            if (!Double.isNaN(s.jointError())) {
                errors.add(s.jointErrorInSpacings());
            }
        }
        java.util.Collections.sort(errors);
        double median = errors.get(errors.size() / 2);
        // measured: 0.80 spacings before the reseeding, 0.61 before the fusion, 0.37 after it (fused
        // segmentations, and parts a discovery left unlinked, get a joint by contact), 0.29 since the
        // search by contact place, 0.3004 since the second search at a lower hidden charge, 0.327 since
        // enclosed pieces of hull are kept (23 of the 90 segmentations changed); the target is 1.5
        assertTrue(median <= 0.33, "median joint error " + median + " spacings");
    }

    @Test
    void everyCaseOfTheCatalogIsScored() {
        assertEquals(BenchmarkCatalog.cases().size(), scores.size());
    }

    @Test
    void eachTierStaysAtItsMeasuredLevel() {
        StringBuilder report = new StringBuilder();
        for (Tier tier : Tier.values()) {
            int right = 0, n = 0;
            double sum = 0;
            for (Score s : scores) {
                if (BenchmarkCatalog.tierOf(s.name()) == tier) {
                    n++;
                    right += s.isCorrect(0.9) ? 1 : 0;
                    sum += s.accuracy();
                }
            }
            double mean = sum / Math.max(1, n);
            report.append(String.format(java.util.Locale.ROOT, "%s: %d/%d right, mean accuracy %.3f%n", tier.label(),
                    right, n, mean));
            assertTrue(right >= RIGHT_FLOOR.get(tier), tier.label() + ": " + right + " right < "
                    + RIGHT_FLOOR.get(tier) + "\n" + report);
            assertTrue(mean >= ACCURACY_FLOOR.get(tier), tier.label() + ": mean accuracy " + mean + " < "
                    + ACCURACY_FLOOR.get(tier) + "\n" + report);
        }
        System.out.print(report);
    }
}
