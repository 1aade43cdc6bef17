package org.rigidparts.select;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.rigidparts.Method;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.eval.Benchmark;
import org.rigidparts.eval.Score;
import org.rigidparts.generate.CaseGenerator;
import org.rigidparts.generate.GeneratedCase;
import org.rigidparts.generate.Splits;

/**
 * Pair 151 of the test split: a body with six legs, densely outlined. Two
 * legs on either side of it turn by 14 and 10 degrees; without the cost per
 * piece and the split move one motion took both (six parts, accuracy 0.91,
 * measured), with them the method gives all seven parts.
 */
class SplitMoveTest {
    private final GeneratedCase pair = CaseGenerator.generate(Splits.spec(Splits.Split.TEST, 151));
    private final PointSet p1 = pair.pose(1).points();
    private final PointSet p2 = pair.pose(2).points();
    private final SegmentationOptions options = SegmentationOptions.defaults();

    @Test
    void theMethodFindsTheSevenParts() {
        Score s = Benchmark.score(pair.spec().name(), p1, p2, pair.truth(), Method.ENERGY, options);
        assertEquals(7, s.predictedParts());
        assertTrue(s.accuracy() >= 0.98, "accuracy " + s.accuracy());
    }
}
