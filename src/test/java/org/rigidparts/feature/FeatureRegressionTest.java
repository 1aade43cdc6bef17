package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.rigidparts.Method;
import org.rigidparts.TestFiles;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.eval.Benchmark;
import org.rigidparts.eval.Score;
import org.rigidparts.imagej.CaseFiles;

/**
 * The feature pipeline on every committed case, with the default parameters.
 * Floors sit just under the measured accuracy (docs/benchmarks.md); the run is
 * deterministic. Cases it gets wrong are asserted wrong, so that a change that
 * fixes one shows up here and its expectation is raised.
 */
class FeatureRegressionTest {
    static Stream<Arguments> cases() {
        return Stream.of(
                // case, accuracy floor, right (true part count and accuracy >= 0.90)
                Arguments.of("chain2-dense", 0.99, true),
                Arguments.of("chain2-traced", 0.99, true),
                Arguments.of("chain3-dense", 0.99, true),
                Arguments.of("chain3-traced", 0.99, true),
                Arguments.of("lamp-dense", 0.99, true),
                Arguments.of("lamp-traced", 0.99, true),
                Arguments.of("puppet-arms-dense", 0.99, true),
                Arguments.of("puppet-arms-traced", 0.99, true),
                Arguments.of("puppet-legs-dense", 0.99, true),
                Arguments.of("puppet-legs-traced", 0.99, true),
                Arguments.of("puppet-near-dense", 0.99, true),
                Arguments.of("puppet-near-traced", 0.97, true),
                Arguments.of("puppet-noise-dense", 0.99, true),
                Arguments.of("puppet-noise-traced", 0.99, true),
                Arguments.of("puppet-rotated-dense", 0.99, true),
                Arguments.of("puppet-rotated-traced", 0.99, true),
                Arguments.of("puppet-strong-dense", 0.99, true),
                Arguments.of("puppet-strong-traced", 0.99, true),
                Arguments.of("puppet-touch-dense", 0.97, true),
                Arguments.of("puppet-touch-traced", 0.98, true));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("cases")
    void featurePipelineOnTestData(String name, double minAccuracy, boolean right) {
        CaseFiles c = CaseFiles.read(new File(TestFiles.testData(), name + ".tif"));
        Score s = Benchmark.score(name, c.points(1), c.points(2), c.truth(), Method.FEATURE,
                SegmentationOptions.defaults());
        assertTrue(s.accuracy() >= minAccuracy, name + ": accuracy " + s.accuracy() + " < " + minAccuracy);
        if (right) {
            assertEquals(s.trueParts(), s.predictedParts(), name + ": part count");
            assertTrue(s.isCorrect(0.9), name);
        } else {
            assertFalse(s.isCorrect(0.9), name + " now succeeds: raise its expectation");
        }
    }
}
