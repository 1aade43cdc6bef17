package org.rigidparts.generate;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.rigidparts.eval.GroundTruth;
import org.rigidparts.eval.TrueJoint;

/** The split benchmark: balanced, apart, and true to what two poses can tell. */
class SplitsTest {
    @Test
    void everySplitBalancesItsFamiliesTiersAndKindsAndNoTwoShareASeed() {
        Set<Long> seeds = new HashSet<>();
        for (Splits.Split split : Splits.Split.values()) {
            Map<String, Integer> cells = new HashMap<>();
            Map<String, Integer> kinds = new HashMap<>();
            Set<String> names = new HashSet<>();
            for (CaseSpec c : Splits.cases(split, Splits.DEFAULT_PAIRS)) {
                assertTrue(seeds.add(c.seed), "seed " + c.seed + " twice");
                assertTrue(names.add(c.name()), c.name());
                String[] w = c.name().split("-");
                assertEquals(split.label(), w[0]);
                cells.merge(c.name().replaceAll("^[a-z]+-\\d+-(.*)-(easy|medium|hard)-.*$", "$1/$2"), 1,
                        Integer::sum);
                kinds.merge(c.name().replaceAll("^.*-(easy|medium|hard)-(dense|traced|sparse).*$", "$2"), 1,
                        Integer::sum);
            }
            assertEquals(ObjectFamilies.Family.values().length * Splits.Tier.values().length, cells.size(),
                    cells.toString());
            for (int n : cells.values()) {
                assertEquals(13, n, cells.toString());
            }
            assertEquals(3, kinds.size(), kinds.toString());
            for (int n : kinds.values()) {
                assertTrue(n >= 96, kinds.toString());
            }
        }
        assertTrue(Splits.DEFAULT_PAIRS >= 300);
    }

    @Test
    void aJointThatKeepsItsAngleMakesOneTruePartAndNoTrueJoint() {
        // a chain of three whose middle joint does not move: parts 1 and 2 are one
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("chain");
        int p = b.root("a", new Ellipse(30, 0, 32, 10, 0));
        p = b.child("b", p, 60, 0, 0, 6, new Ellipse(30, 0, 32, 8, 0));
        b.child("c", p, 60, 0, 0, 6, new Ellipse(30, 0, 32, 8, 0));
        ArticulatedModel m = b.build();
        int[] labels = Splits.trueLabels(m, new boolean[] {false, true, false});
        assertEquals(java.util.Arrays.toString(new int[] {1, 1, 2}), java.util.Arrays.toString(labels));
        CaseSpec spec = new CaseSpec("chain", "", m, new Pose(0, 0, 0, 0, 20, 0), new Pose(0, 0, 0, 0, 20, 40),
                Sampling.DENSE, 0, 1, SamplingStyle.PLAIN, labels);
        GeneratedCase g = CaseGenerator.generate(spec);
        GroundTruth t = g.truth();
        Set<Integer> seen = new HashSet<>();
        for (int i = 0; i < t.size(1); i++) {
            seen.add(t.label(1, i));
        }
        assertEquals(new HashSet<>(java.util.Arrays.asList(1, 2)), seen);
        List<TrueJoint> joints = g.trueJoints();
        assertEquals(1, joints.size());
        assertEquals(1, joints.get(0).partA());
        assertEquals(2, joints.get(0).partB());
    }

    @Test
    void movingJointsTurnByTenDegreesToTheTiersMostAndStillOnesNotAtAll() {
        Random rng = new Random(21);
        for (Splits.Tier tier : Splits.Tier.values()) {
            for (int k = 0; k < 20; k++) {
                ArticulatedModel m = ObjectFamilies.draw(ObjectFamilies.Family.ELLIPSES, rng);
                boolean[] still = new boolean[m.partCount()];
                Pose[] pair = PosePairs.draw(m, tier, rng, still);
                for (int i = 1; i < m.partCount(); i++) {
                    double change = Math.abs(pair[1].jointDegrees(i) - pair[0].jointDegrees(i));
                    if (still[i]) {
                        assertEquals(0, change, 0);
                    } else {
                        assertTrue(change >= Splits.MIN_JOINT_CHANGE - 1e-9 && change <= tier.maxJointChange + 1e-9,
                                tier + " joint " + i + " changed " + change);
                    }
                }
                assertTrue(Math.abs(pair[1].rootDegrees - pair[0].rootDegrees) <= tier.maxTurn + 1e-9);
                assertFalse(still[0], "the root has no joint");
            }
        }
    }

    @Test
    void twoLegsOnOneHingeThatTurnAlikeAreOnePartToTwoPoses() {
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("two legs");
        int root = b.root("body", new Ellipse(30, 0, 32, 10, 0));
        b.child("leg a", root, 60, 0, 0, 6, new Ellipse(30, 0, 32, 8, 0));
        b.child("leg b", root, 60, 0, 40, 6, new Ellipse(30, 0, 32, 8, 0));
        ArticulatedModel m = b.build();
        int[] labels = {1, 2, 3};
        Pose rest = new Pose(0, 0, 0, 0, 0, 0);
        double alike = PosePairs.leastRelativeMotion(m, new Pose[] {rest, new Pose(0, 0, 0, 0, 15, 15)}, labels);
        assertEquals(0, alike, 1e-9);
        double apart = PosePairs.leastRelativeMotion(m, new Pose[] {rest, new Pose(0, 0, 0, 0, 15, 30)}, labels);
        // turning by 15 degrees about the joint moves a point r from it by 2 sin(7.5 deg) r, and no outline
        // pixel of these parts lies more than 64 units from the joint
        assertTrue(apart > 2 && apart < 2 * Math.sin(Math.toRadians(7.5)) * 64, "" + apart);
        // the pose-2 root's place and angle move every part alike
        double moved = PosePairs.leastRelativeMotion(m, new Pose[] {rest, new Pose(40, -25, 70, 0, 15, 30)}, labels);
        assertEquals(apart, moved, 1e-9);
        assertEquals(Double.POSITIVE_INFINITY, PosePairs.leastRelativeMotion(m,
                new Pose[] {rest, new Pose(0, 0, 0, 0, 15, 30)}, new int[] {1, 1, 1}), 0);
    }

    @Test
    void everyDrawnPairMovesItsTruePartsAtLeastTwoPixelsApart() {
        Random rng = new Random(5);
        int kept = 0;
        for (int k = 0; k < 30; k++) {
            ArticulatedModel m = ObjectFamilies.draw(ObjectFamilies.Family.values()[k % 8], rng);
            boolean[] still = new boolean[m.partCount()];
            double[] size = new double[1];
            double extent = PosePairs.restExtent(m);
            Pose[] pair = Splits.drawApart(m, extent, Splits.Tier.EASY, rng, still, size);
            double apart = PosePairs.leastRelativeMotion(m, pair, Splits.trueLabels(m, still)) * size[0] / extent;
            kept += apart >= Splits.MIN_RELATIVE_MOTION ? 1 : 0;
        }
        // only a pair that no draw could separate keeps its last draw
        assertEquals(30, kept);
    }

    @Test
    void objectsSpanOneHundredToTwoThousandPixels() {
        double smallest = Double.POSITIVE_INFINITY, largest = 0;
        for (int i = 0; i < 48; i++) {
            GeneratedCase g = CaseGenerator.generate(Splits.spec(Splits.Split.TUNE, i));
            double side = Math.max(g.width(), g.height()) - 2 * CaseGenerator.MARGIN;
            smallest = Math.min(smallest, side);
            largest = Math.max(largest, side);
        }
        assertTrue(smallest >= 0.8 * Splits.MIN_SIZE && largest <= 3 * Splits.MAX_SIZE, smallest + " to " + largest);
        assertTrue(smallest < 300 && largest > 900, smallest + " to " + largest);
    }
}
