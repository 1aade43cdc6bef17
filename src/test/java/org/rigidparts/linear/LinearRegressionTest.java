package org.rigidparts.linear;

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
 * The linear pipeline on every committed case, with the default parameters.
 * Floors sit just under the measured accuracy (docs/benchmarks.md). As the
 * thesis reports (3.6, 3.7), it gets chains right and over-segments objects
 * where one part links to more than two others: those cases are expected to
 * fail, and the test says so.
 */
class LinearRegressionTest {
    static Stream<Arguments> cases() {
        return Stream.of(
                // case, accuracy floor, right (true part count and accuracy >= 0.90)
                Arguments.of("chain2-dense", 0.99, true),
                Arguments.of("chain2-traced", 0.99, true),
                Arguments.of("chain3-dense", 0.99, true),
                Arguments.of("chain3-traced", 0.96, true),
                Arguments.of("lamp-dense", 0.85, false),
                Arguments.of("lamp-traced", 0.93, true),
                Arguments.of("puppet-arms-dense", 0.18, false),
                Arguments.of("puppet-arms-traced", 0.15, false),
                Arguments.of("puppet-legs-dense", 0.10, false),
                Arguments.of("puppet-legs-traced", 0.23, false),
                Arguments.of("puppet-near-dense", 0.14, false),
                Arguments.of("puppet-near-traced", 0.22, false),
                Arguments.of("puppet-noise-dense", 0.18, false),
                Arguments.of("puppet-noise-traced", 0.14, false),
                Arguments.of("puppet-rotated-dense", 0.06, false),
                Arguments.of("puppet-rotated-traced", 0.19, false),
                Arguments.of("puppet-strong-dense", 0.15, false),
                Arguments.of("puppet-strong-traced", 0.13, false),
                Arguments.of("puppet-touch-dense", 0.22, false),
                Arguments.of("puppet-touch-traced", 0.29, false));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("cases")
    void linearPipelineOnTestData(String name, double minAccuracy, boolean right) {
        CaseFiles c = CaseFiles.read(new File(TestFiles.testData(), name + ".tif"));
        Score s = Benchmark.score(name, c.points(1), c.points(2), c.truth(), Method.LINEAR,
                SegmentationOptions.defaults());
        assertTrue(s.accuracy() >= minAccuracy, name + ": accuracy " + s.accuracy() + " < " + minAccuracy);
        if (right) {
            assertEquals(s.trueParts(), s.predictedParts(), name + ": part count");
            assertTrue(s.isCorrect(0.9), name);
            assertTrue(s.jointError() <= 1.5 * 7.3, name + ": joint error " + s.jointError());
        } else {
            assertFalse(s.isCorrect(0.9), name + " now succeeds: raise its expectation");
            assertTrue(s.predictedParts() > s.trueParts(), name + ": expected over-segmentation");
        }
    }
}
