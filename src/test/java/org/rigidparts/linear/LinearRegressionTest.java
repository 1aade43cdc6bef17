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
 * Floors sit just under the measured accuracy and, for the cases it gets
 * right, joint-error ceilings just above the measured error, 5 % or more
 * (docs/benchmarks.md). As the
 * thesis reports (3.6, 3.7), it gets chains right and over-segments objects
 * where one part links to more than two others: those cases are expected to
 * fail, and the test says so.
 */
class LinearRegressionTest {
    /** Marks a case the pipeline gets wrong. */
    private static final double WRONG = -1;

    static Stream<Arguments> cases() {
        return Stream.of(
                // case, accuracy floor, and for a right case (true part count and accuracy >= 0.90)
                // a ceiling on its median joint error just above the measured one, px
                Arguments.of("chain2-dense", 0.99, 0.80),
                Arguments.of("chain2-traced", 0.99, 6.85),
                Arguments.of("chain3-dense", 0.99, 1.70),
                Arguments.of("chain3-traced", 0.96, 7.75),
                Arguments.of("lamp-dense", 0.85, WRONG),
                Arguments.of("lamp-traced", 0.93, 6.50),
                Arguments.of("puppet-arms-dense", 0.18, WRONG),
                Arguments.of("puppet-arms-traced", 0.15, WRONG),
                Arguments.of("puppet-legs-dense", 0.10, WRONG),
                Arguments.of("puppet-legs-traced", 0.23, WRONG),
                Arguments.of("puppet-near-dense", 0.14, WRONG),
                Arguments.of("puppet-near-traced", 0.22, WRONG),
                Arguments.of("puppet-noise-dense", 0.18, WRONG),
                Arguments.of("puppet-noise-traced", 0.14, WRONG),
                Arguments.of("puppet-rotated-dense", 0.06, WRONG),
                Arguments.of("puppet-rotated-traced", 0.19, WRONG),
                Arguments.of("puppet-strong-dense", 0.15, WRONG),
                Arguments.of("puppet-strong-traced", 0.13, WRONG),
                Arguments.of("puppet-touch-dense", 0.22, WRONG),
                Arguments.of("puppet-touch-traced", 0.29, WRONG));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("cases")
    void linearPipelineOnTestData(String name, double minAccuracy, double maxJointError) {
        CaseFiles c = CaseFiles.read(new File(TestFiles.testData(), name + ".tif"));
        Score s = Benchmark.score(name, c.points(1), c.points(2), c.truth(), Method.LINEAR,
                SegmentationOptions.defaults());
        assertTrue(s.accuracy() >= minAccuracy, name + ": accuracy " + s.accuracy() + " < " + minAccuracy);
        if (maxJointError != WRONG) {
            assertEquals(s.trueParts(), s.predictedParts(), name + ": part count");
            assertTrue(s.isCorrect(0.9), name);
            assertTrue(s.jointError() <= maxJointError, name + ": joint error " + s.jointError() + " px > "
                    + maxJointError);
        } else {
            assertFalse(s.isCorrect(0.9), name + " now succeeds: raise its expectation");
            assertTrue(s.predictedParts() > s.trueParts(), name + ": expected over-segmentation");
        }
    }
}
