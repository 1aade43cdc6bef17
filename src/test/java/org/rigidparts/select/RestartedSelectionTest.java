package org.rigidparts.select;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.rigidparts.Method;
import org.rigidparts.core.Deadline;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.core.StageTimer;
import org.rigidparts.eval.Benchmark;
import org.rigidparts.eval.GroundTruth;
import org.rigidparts.eval.Score;
import org.rigidparts.feature.FeatureProposals;
import org.rigidparts.generate.CaseGenerator;
import org.rigidparts.generate.GeneratedCase;
import org.rigidparts.generate.Splits;

/**
 * Pair 223 of the tune split: a legged body of ten true parts, drawn dense.
 * The greedy first choice leads the search to three motions, most legs
 * short; a start with one of its picks barred finds all ten parts at a
 * lower energy (accuracy 0.963).
 */
class RestartedSelectionTest {
    private final GeneratedCase pair = CaseGenerator.generate(Splits.spec(Splits.Split.TUNE, 223));
    private final PointSet p1 = pair.pose(1).points();
    private final PointSet p2 = pair.pose(2).points();
    private final SegmentationOptions options = SegmentationOptions.defaults();

    @Test
    void aBarredPickLeadsToTheLowerEnergyOfTheTrueParts() {
        EnergyModel model = new EnergyModel(p1, p2, options);
        MotionSelection single = model.selection(Deadline.NONE);
        MotionSelection.Result one = run(model, single);
        MotionSelection.Result best = run(model, null);
        double e1 = single.energyOf(one.labels, motions(one)), e2 = single.energyOf(best.labels, motions(best));
        assertEquals(3, used(one), "the first start alone keeps three motions");
        assertEquals(10, used(best), "the restarts keep ten");
        assertTrue(e2 < e1, "the restarts' answer costs less: " + e2 + " against " + e1);
    }

    @Test
    void theMethodFindsAllTenParts() {
        GroundTruth truth = pair.truth();
        Score s = Benchmark.score(pair.spec().name(), p1, p2, truth, Method.ENERGY, options);
        assertEquals(10, s.predictedParts());
        assertTrue(s.accuracy() >= 0.95, "accuracy " + s.accuracy());
    }

    /** The first start alone into {@code single}, or the restarted search when it is null. */
    private MotionSelection.Result run(EnergyModel model, MotionSelection single) {
        StageTimer timer = new StageTimer(ProgressListener.NONE);
        FeatureProposals proposer = new FeatureProposals(model.pose1, model.pose2, options, model.resolution,
                model.scale, timer);
        MotionSelection.Proposer more = EnergySegmentation.asking(proposer, model.pose1.size());
        List<RigidTransform> first = proposer.initial();
        return single != null ? single.run(first, more) : RestartedSelection.run(model, timer, first, more);
    }

    private static List<RigidTransform> motions(MotionSelection.Result r) {
        return Arrays.asList(r.motions).subList(1, r.motions.length);
    }

    private static int used(MotionSelection.Result r) {
        boolean[] in = new boolean[r.motions.length];
        for (int f : r.labels) {
            in[f] = true;
        }
        int c = 0;
        for (int k = 1; k < in.length; k++) {
            c += in[k] ? 1 : 0;
        }
        return c;
    }
}
