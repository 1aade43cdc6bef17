package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.eval.Evaluator;
import org.rigidparts.eval.Score;
import org.rigidparts.generate.ArticulatedModel;
import org.rigidparts.generate.BenchmarkCatalog;
import org.rigidparts.generate.CaseGenerator;
import org.rigidparts.generate.CaseSpec;
import org.rigidparts.generate.GeneratedCase;
import org.rigidparts.generate.Models;
import org.rigidparts.generate.Pose;
import org.rigidparts.generate.Sampling;

/**
 * Traced pairs of the benchmark's objects at seeds of their own that stopped
 * the feature pipeline with Index -1 in GlobalRefinement.label: a runner-up
 * of RANSAC whose first part the erosion left too small detected nothing,
 * and the refinement of no part had no label to give. Drawn here, so the
 * inputs are built in the test; the accuracy floors sit just under what they
 * give now. The animal's ten parts come back as five (its legs merge with
 * the body, the under-segmentation of small legs of issue 39): only its
 * floor is asserted.
 */
class FormerlyCrashingPairsTest {
    @ParameterizedTest(name = "{0} {1} seed {2}")
    @CsvSource({"puppet, EASY, 30007, true, 0.93", "animal, MEDIUM, 20011, false, 0.62"})
    void aDiscoveryThatFindsNothingNoLongerStopsTheSearch(String object, BenchmarkCatalog.Tier tier, long seed,
            boolean rightCount, double minAccuracy) {
        ArticulatedModel model = object.equals("puppet") ? Models.puppet() : Models.animal();
        double upright = object.equals("puppet") ? -90 : 0;
        Pose[] pair = BenchmarkCatalog.posePair(model, upright, tier, new Random(seed));
        GeneratedCase c = CaseGenerator.generate(new CaseSpec(object, object, model, pair[0], pair[1],
                Sampling.TRACED, 0, seed));
        Segmentation s = FeaturePipeline.run(c.pose(1).points(), c.pose(2).points(), SegmentationOptions.defaults(),
                ProgressListener.NONE);
        Score score = Evaluator.evaluate(object, s, c.truth());
        if (rightCount) {
            assertEquals(score.trueParts(), score.predictedParts(), "part count");
        }
        assertTrue(score.accuracy() >= minAccuracy, "accuracy " + score.accuracy());
    }
}
