package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.rigidparts.generate.LargeHull;

class ThinningTest {
    @Test
    void keptPointsAreSpacedAndCoverEveryPoint() {
        PointSet ring = CurveDistanceTest.circle(150, 1, 0);
        double spacing = 6;
        int[] kept = Thinning.poissonDisc(ring, spacing);
        PointSet k = ring.subset(kept);
        GridIndex index = new GridIndex(k, spacing);
        for (int i = 0; i < k.size(); i++) {
            int j = index.nearestExcluding(k.x(i), k.y(i), i);
            assertTrue(Math.hypot(k.x(j) - k.x(i), k.y(j) - k.y(i)) >= spacing, "two kept points too close");
        }
        for (int i = 0; i < ring.size(); i++) {
            assertTrue(index.anyWithin(ring.x(i), ring.y(i), spacing), "point " + i + " not covered");
        }
        // along a curve, kept points lie between one and two spacings apart
        double length = 2 * Math.PI * 150;
        assertTrue(kept.length >= length / (2 * spacing) && kept.length <= length / spacing, "kept " + kept.length);
        assertArrayEquals(kept, Thinning.poissonDisc(ring, spacing));
    }

    @Test
    void aDensePairIsThinnedToTheWorkingSizeAndLabelsReachEveryPoint() {
        LargeHull.Pose2D[] pair = LargeHull.puppetPair(10_000);
        SegmentationOptions options = SegmentationOptions.defaults();
        PreparedPair full = PreparedPair.prepare(pair[0].points, pair[1].points, options);
        assertSame(full, full.thinned(0));
        assertSame(full, full.thinned(20_000));
        PreparedPair work = full.thinned(1000);
        assertTrue(work.isThinned());
        assertSame(full, work.full());
        assertEquals(full.resolution(), work.inputResolution(), 0);
        for (int pose = 1; pose <= 2; pose++) {
            int n = work.object(pose).size();
            assertTrue(n <= 1000 && n >= 600, "pose " + pose + ": " + n + " working points");
        }
        // the thinned poses are sampled like a tracing at the working spacing
        assertTrue(work.resolution() > 5 * full.resolution(), "working resolution " + work.resolution());
        // labels given per working point reach every input point, from a working point nearby
        int[] own = new int[work.object(1).size()];
        for (int k = 0; k < own.length; k++) {
            own[k] = k + 1;
        }
        int[] spread = work.inputLabels(1, own);
        assertEquals(pair[0].points.size(), spread.length);
        for (int i = 0; i < spread.length; i++) {
            assertTrue(spread[i] > 0, "input point " + i + " has no label");
            int k = spread[i] - 1, input = work.inputIndex(1, k);
            double d = Math.hypot(pair[0].points.x(input) - pair[0].points.x(i),
                    pair[0].points.y(input) - pair[0].points.y(i));
            assertTrue(d <= 2 * work.resolution(), "label from " + d + " px away");
        }
    }
}
