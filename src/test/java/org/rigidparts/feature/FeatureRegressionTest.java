package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertEquals;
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
 * The feature pipeline on every committed case, with the default parameters:
 * the true part count, an accuracy floor just under the measured one and a
 * ceiling on the median joint error just above it (5 % and at least 0.05 px,
 * docs/benchmarks.md); the run is deterministic.
 */
class FeatureRegressionTest {
    static Stream<Arguments> cases() {
        return Stream.of(
                // case, accuracy floor, joint error ceiling (px); every case is right
                // (true part count and accuracy >= 0.90)
                Arguments.of("chain2-dense", 0.99, 0.25),
                Arguments.of("chain2-traced", 0.99, 0.55),
                Arguments.of("chain3-dense", 0.99, 0.20),
                Arguments.of("chain3-traced", 0.99, 0.85),
                Arguments.of("lamp-dense", 0.99, 0.90),
                Arguments.of("lamp-traced", 0.99, 6.00),
                Arguments.of("puppet-arms-dense", 0.99, 0.25),
                Arguments.of("puppet-arms-traced", 0.99, 1.50),
                Arguments.of("puppet-legs-dense", 0.99, 0.40),
                Arguments.of("puppet-legs-traced", 0.99, 2.30),
                Arguments.of("puppet-near-dense", 0.99, 0.45),
                Arguments.of("puppet-near-traced", 0.97, 3.20),
                Arguments.of("puppet-noise-dense", 0.99, 0.40),
                Arguments.of("puppet-noise-traced", 0.99, 1.85),
                Arguments.of("puppet-rotated-dense", 0.99, 0.50),
                Arguments.of("puppet-rotated-traced", 0.99, 1.10),
                Arguments.of("puppet-strong-dense", 0.99, 0.20),
                Arguments.of("puppet-strong-traced", 0.99, 0.80),
                Arguments.of("puppet-touch-dense", 0.97, 0.70),
                Arguments.of("puppet-touch-traced", 0.98, 4.65));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("cases")
    void featurePipelineOnTestData(String name, double minAccuracy, double maxJointError) {
        CaseFiles c = CaseFiles.read(new File(TestFiles.testData(), name + ".tif"));
        Score s = Benchmark.score(name, c.points(1), c.points(2), c.truth(), Method.FEATURE,
                SegmentationOptions.defaults());
        assertEquals(s.trueParts(), s.predictedParts(), name + ": part count");
        assertTrue(s.accuracy() >= minAccuracy, name + ": accuracy " + s.accuracy() + " < " + minAccuracy);
        assertTrue(s.jointError() <= maxJointError, name + ": joint error " + s.jointError() + " px > "
                + maxJointError);
    }
}
