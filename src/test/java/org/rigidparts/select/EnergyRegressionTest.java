package org.rigidparts.select;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.util.function.Function;
import org.junit.jupiter.api.Test;
import org.rigidparts.Method;
import org.rigidparts.TestFiles;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.eval.Benchmark;
import org.rigidparts.eval.Score;
import org.rigidparts.imagej.CaseFiles;

/**
 * The energy method on the 20 committed cases, with the default parameters.
 * This holds what it measured, just under: all six chains and lamps right
 * (true part count, accuracy at least 0.90), 18 of 20 in all, mean accuracy
 * 0.983. The two it misses, puppet-near-traced and puppet-touch-traced, it
 * misses with the true motions too (below). Runs are deterministic.
 */
class EnergyRegressionTest {
    private static final String[] CASES = {"chain2-dense", "chain2-traced", "chain3-dense", "chain3-traced",
        "lamp-dense", "lamp-traced", "puppet-arms-dense", "puppet-arms-traced", "puppet-legs-dense",
        "puppet-legs-traced", "puppet-near-dense", "puppet-near-traced", "puppet-noise-dense", "puppet-noise-traced",
        "puppet-rotated-dense", "puppet-rotated-traced", "puppet-strong-dense", "puppet-strong-traced",
        "puppet-touch-dense", "puppet-touch-traced"};

    /** Right cases, right chains and lamps, mean accuracy and the wrong cases' names, for one way to score. */
    private static final class Tally {
        int right;
        int simpleRight;
        double sum;
        final StringBuilder wrong = new StringBuilder();

        Tally(Function<CaseFiles, Score> scorer) {
            for (String name : CASES) {
                Score s = scorer.apply(CaseFiles.read(new File(TestFiles.testData(), name + ".tif")));
                boolean ok = s.trueParts() == s.predictedParts() && s.accuracy() >= 0.90;
                right += ok ? 1 : 0;
                simpleRight += ok && !name.startsWith("puppet") ? 1 : 0;
                sum += s.accuracy();
                if (!ok) {
                    wrong.append(' ').append(name);
                }
            }
        }

        double mean() {
            return sum / CASES.length;
        }
    }

    @Test
    void energyMethodOnTestDataHoldsItsMeasuredFloor() {
        Tally t = new Tally(c -> Benchmark.score(c.name(), c.points(1), c.points(2), c.truth(), Method.ENERGY,
                SegmentationOptions.defaults()));
        assertTrue(t.simpleRight >= 6, t.simpleRight + " of 6 chains and lamps right; wrong:" + t.wrong);
        assertTrue(t.right >= 18, t.right + " of 20 right; wrong:" + t.wrong);
        assertTrue(t.mean() >= 0.982, "mean accuracy " + t.mean());
    }

    /**
     * The energy given the generator's true motions as its only proposals
     * (evaluate --proposals truth): measured 18 of 20 right, mean accuracy
     * 0.986. The two it misses, puppet-near-traced and puppet-touch-traced,
     * lose a part their neighbours' motions explain within the cutoff.
     */
    @Test
    void withTheTrueMotionsAsProposalsTheEnergyFindsTheParts() {
        Tally t = new Tally(c -> Benchmark.scoreWithTrueMotions(c.name(), c.points(1), c.points(2), c.truth(),
                SegmentationOptions.defaults()));
        assertTrue(t.right >= 18, t.right + " of 20 right; wrong:" + t.wrong);
        assertTrue(t.mean() >= 0.985, "mean accuracy " + t.mean());
    }
}
