package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.IntList;
import org.rigidparts.core.Neighbourhoods;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

/** The search helpers of the feature pipeline beyond the thesis: pair order, distance table, missed parts, hinges. */
class SearchPartsTest {
    @Test
    void pairOrderVisitsEveryUnorderedPairOnce() {
        LrpRansac.PairOrder order = LrpRansac.PairOrder.of(12, 1000, new Random(3));
        assertNotNull(order);
        assertEquals(66, order.size());
        Set<Integer> seen = new HashSet<>();
        for (int k = 0; k < order.size(); k++) {
            int a = order.first[k], b = order.second[k];
            assertTrue(a < b && b < 12);
            assertTrue(seen.add(a * 12 + b), "pair " + a + "," + b + " twice");
        }
        assertNull(LrpRansac.PairOrder.of(100, 4949, new Random(3)), "4950 pairs exceed the budget");
    }

    @Test
    void theDistanceTableMatchesLikeTheHistograms() {
        Random r = new Random(5);
        int bins = 25, n1 = 120, n2 = 140;
        double[] f1 = new double[n1 * bins], f2 = new double[n2 * bins];
        for (int i = 0; i < f1.length; i++) {
            f1[i] = r.nextInt(5) == 0 ? 0 : r.nextDouble() * 100;
        }
        for (int i = 0; i < f2.length; i++) {
            f2[i] = r.nextInt(5) == 0 ? 0 : r.nextDouble() * 100;
        }
        Descriptors d1 = new Descriptors(null, f1, bins), d2 = new Descriptors(null, f2, bins);
        DistanceTable table = DistanceTable.of(d1, d2, HistogramDistance.CHI_SQUARE);
        int[] c1 = {3, 7, 8, 20, 50, 51, 90, 119}, c2 = IntList.range(n2);
        Correspondences direct = FeatureMatcher.reciprocal(f1, c1, f2, c2, bins, HistogramDistance.CHI_SQUARE);
        Correspondences viaTable = FeatureMatcher.reciprocal(c1, c2, table);
        assertEquals(direct.size(), viaTable.size());
        for (int k = 0; k < direct.size(); k++) {
            assertEquals(direct.source(k), viaTable.source(k));
            assertEquals(direct.target(k), viaTable.target(k));
        }
    }

    @Test
    void histogramsRepeatedToTheBitShareAnEntryThatIsEachPairsDistance() {
        Random r = new Random(8);
        int bins = 25, n1 = 90, n2 = 70;
        double[] f1 = new double[n1 * bins], f2 = new double[n2 * bins];
        for (double[] f : new double[][] {f1, f2}) {
            int n = f.length / bins;
            for (int i = 0; i < n; i++) {
                if (i >= 10 && r.nextInt(3) == 0) {
                    // a copy of an earlier histogram, as straight stretches of a hull give
                    System.arraycopy(f, r.nextInt(i) * bins, f, i * bins, bins);
                } else {
                    for (int k = 0; k < bins; k++) {
                        f[i * bins + k] = r.nextInt(3) == 0 ? 0 : r.nextInt(4) * 12.5;
                    }
                }
            }
        }
        f1[5 * bins + 3] = -0.0; // equal to 0 but not the same bits: kept apart
        int[] groups = new int[n1];
        int distinct = DistanceTable.distinct(f1, n1, bins, groups).length;
        assertTrue(distinct < n1 - 15, distinct + " distinct of " + n1);
        for (HistogramDistance d : HistogramDistance.values()) {
            DistanceTable table = DistanceTable.of(new Descriptors(null, f1, bins), new Descriptors(null, f2, bins), d);
            for (int a = 0; a < n1; a++) {
                for (int b = 0; b < n2; b++) {
                    assertEquals(d.between(f1, a * bins, f2, b * bins, bins), table.between(a, b), 0.0,
                            d + " " + a + "," + b);
                }
            }
        }
    }

    /** Two blobs side by side in pose 1; in pose 2 each moved by its own motion. */
    private static PointSet[] twoBlobs(RigidTransform a, RigidTransform b) {
        PointSet left = Shapes.blob(400), right = Shapes.blob(400).transformed(new RigidTransform(0.7, 700, 0));
        PointSet pose1 = concat(left, right), pose2 = concat(left.transformed(a), right.transformed(b));
        return new PointSet[] {pose1, pose2};
    }

    private static PointSet concat(PointSet a, PointSet b) {
        double[] x = new double[a.size() + b.size()], y = new double[x.length];
        for (int i = 0; i < a.size(); i++) {
            x[i] = a.x(i);
            y[i] = a.y(i);
        }
        for (int i = 0; i < b.size(); i++) {
            x[a.size() + i] = b.x(i);
            y[a.size() + i] = b.y(i);
        }
        return new PointSet(x, y);
    }

    @Test
    void aMissedPartIsAnUnexplainedPieceAndItsMotionIsFound() {
        RigidTransform a = new RigidTransform(0.2, 30, -10), b = new RigidTransform(-1.1, 900, 700);
        PointSet[] p = twoBlobs(a, b);
        Normals n1 = Normals.estimate(p[0], Neighbourhoods.build(p[0], Integer.MAX_VALUE, 8));
        Normals n2 = Normals.estimate(p[1], Neighbourhoods.build(p[1], Integer.MAX_VALUE, 8));
        // a segmentation that found only the left blob's motion and gave it every point; the
        // blobs are alike, so the right one also fits onto the left one
        int[] labels1 = new int[p[0].size()], labels2 = new int[p[1].size()];
        java.util.Arrays.fill(labels1, 1);
        java.util.Arrays.fill(labels2, 1);
        RigidTransform[] motions = {null, a};
        MissedParts missed = new MissedParts(p[0], p[1], n1, n2, 2, 3, 40, 3, 6, 20);
        List<int[]> pieces = missed.unexplainedPieces(missed.unexplained(1, labels1, labels2, motions));
        assertEquals(1, pieces.size());
        int[] piece = pieces.get(0);
        assertTrue(piece.length > 380 && piece[0] >= 400, "the right blob is the piece");
        // the two blobs look alike: the piece must land on the unexplained one, not on the found one
        MissedParts.Proposal prop = missed.propose(piece, missed.unexplained(2, labels1, labels2, motions));
        assertNotNull(prop);
        assertEquals(Math.toDegrees(-1.1), prop.motion.angleDegrees(), 1.0);
        assertTrue(prop.members1.length > 380 && prop.members2.length > 380);
        for (int j : prop.members2) {
            assertTrue(j >= 400, "pose-2 point " + j + " of the left blob joined the new part");
        }
    }

    @Test
    void aLimbThatTurnedLittleIsSplitOffThePartItWasLeftIn() {
        // a thick bar (x 0..200) with a thinner limb on its right end (x 200..300); in pose 2 the
        // limb turned by 12 degrees about (200, 20) and everything moved by g. The segmentation
        // gave all points to one part with g's motion.
        IntList xs = new IntList(), ys = new IntList();
        for (int x = 0; x <= 200; x += 2) {
            xs.add(x);
            ys.add(0);
            xs.add(x);
            ys.add(40);
        }
        for (int y = 2; y < 40; y += 2) {
            xs.add(0);
            ys.add(y);
        }
        int body = xs.size();
        for (int x = 202; x <= 300; x += 2) {
            xs.add(x);
            ys.add(10);
            xs.add(x);
            ys.add(30);
        }
        for (int y = 12; y < 30; y += 2) {
            xs.add(300);
            ys.add(y);
        }
        double[] x = new double[xs.size()], y = new double[xs.size()];
        for (int i = 0; i < x.length; i++) {
            x[i] = xs.get(i);
            y[i] = ys.get(i);
        }
        PointSet p1 = new PointSet(x, y);
        RigidTransform g = new RigidTransform(0.5, 400, -50);
        RigidTransform turn = RigidTransform.rotationAbout(Math.toRadians(12), 200, 20);
        double[] x2 = new double[x.length], y2 = new double[x.length];
        for (int i = 0; i < x.length; i++) {
            RigidTransform m = i < body ? g : g.after(turn);
            x2[i] = m.applyX(x[i], y[i]);
            y2[i] = m.applyY(x[i], y[i]);
        }
        PointSet p2 = new PointSet(x2, y2);
        int[] labels1 = new int[x.length], labels2 = new int[x.length];
        java.util.Arrays.fill(labels1, 1);
        java.util.Arrays.fill(labels2, 1);
        List<LimbSplits.Proposal> props = new LimbSplits(p1, p2, 2, 6, 10, 10)
                .propose(labels1, labels2, new RigidTransform[] {null, g});
        assertEquals(1, props.size());
        LimbSplits.Proposal prop = props.get(0);
        assertEquals(1, prop.parent);
        assertEquals(Math.toDegrees(0.5) + 12, prop.motion.angleDegrees(), 1.0);
        // the pivot itself is loose along the limb: its straight sides hide a slide along them
        int limb = 0;
        for (int i : prop.members1) {
            assertTrue(i >= body || Math.hypot(x[i] - 200, y[i] - 20) < 15, "body point " + i + " far from the joint");
            limb += i >= body ? 1 : 0;
        }
        assertTrue(limb >= 0.8 * (x.length - body), limb + " limb points of " + (x.length - body));
    }

    @Test
    void aSmallPartWithoutAJointIsUnhingedAndAJointedOneIsNot() {
        // a chain: a long bar (part 1) and a short bar (part 2) turning about their shared end,
        // plus a small piece (part 3) touching the long bar whose motion has its pivot far away
        IntList xs = new IntList(), ys = new IntList(), ls = new IntList();
        for (int x = 0; x <= 200; x++) {
            xs.add(x);
            ys.add(0);
            ls.add(1);
        }
        for (int x = 201; x <= 280; x++) {
            xs.add(x);
            ys.add(0);
            ls.add(2);
        }
        for (int y = 1; y <= 30; y++) {
            xs.add(100);
            ys.add(y);
            ls.add(3);
        }
        double[] x = new double[xs.size()], y = new double[xs.size()];
        for (int i = 0; i < x.length; i++) {
            x[i] = xs.get(i);
            y[i] = ys.get(i);
        }
        PointSet p = new PointSet(x, y);
        RigidTransform one = RigidTransform.IDENTITY;
        // turns by 40 degrees about (200, 0): the joint between bars 1 and 2
        double t = Math.toRadians(40), c = Math.cos(t), s = Math.sin(t);
        RigidTransform two = new RigidTransform(t, 200 - c * 200, -s * 200);
        // turns by 30 degrees about a point 500 px away from everything
        double u = Math.toRadians(30), cu = Math.cos(u), su = Math.sin(u);
        RigidTransform three = new RigidTransform(u, 600 - (cu * 600 - su * 500), 500 - (su * 600 + cu * 500));
        boolean[] drop = Hinges.unhinged(p, ls.toArray(), new RigidTransform[] {null, one, two, three}, 40, 4, 10);
        assertFalse(drop[1], "the largest part stays");
        assertFalse(drop[2], "the jointed bar stays");
        assertTrue(drop[3], "the piece with a far pivot goes");
    }
}
