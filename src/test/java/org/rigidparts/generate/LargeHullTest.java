package org.rigidparts.generate;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.rigidparts.core.Resolution;

class LargeHullTest {
    private static double[] shares(int[] labels, int parts) {
        double[] s = new double[parts + 1];
        for (int l : labels) {
            s[l] += 1.0 / labels.length;
        }
        return s;
    }

    @Test
    void atTheTestDataScaleItDrawsTheRasterisedHullAgain() {
        ArticulatedModel puppet = Models.puppet().scaled(1.2);
        Pose arms = Catalog.puppet(0, 500, 500, -12, 75, 50, 80, 45, 15, -15, 15, -15);
        RenderedPose raster = new HullRenderer(1000, 1000).render(puppet, arms, Sampling.DENSE, 0,
                new java.util.Random(1));
        LargeHull.Pose2D drawn = LargeHull.draw(puppet, arms, 1.0);
        // the same outline: the rounded walk steps by edge neighbours, the raster's boundary also
        // by corners, so the walk has more pixels on slanted stretches (up to sqrt 2 times)
        double ratio = drawn.points.size() / (double) raster.size();
        assertTrue(ratio > 1.0 && ratio < Math.sqrt(2), "points " + drawn.points.size() + " vs " + raster.size());
        org.rigidparts.core.GridIndex index = new org.rigidparts.core.GridIndex(raster.points(), 2);
        for (int i = 0; i < drawn.points.size(); i++) {
            double x = drawn.points.x(i), y = drawn.points.y(i);
            assertTrue(index.anyWithin(x, y, 1.5), "drawn point " + x + ", " + y + " is off the raster's hull");
        }
        int[] truth = new int[raster.size()];
        for (int i = 0; i < truth.length; i++) {
            truth[i] = raster.truth(i);
        }
        double[] a = shares(drawn.labels, puppet.partCount()), b = shares(truth, puppet.partCount());
        for (int k = 0; k <= puppet.partCount(); k++) {
            assertEquals(b[k], a[k], 0.02, "share of part " + k);
        }
        assertEquals(0, a[0], 1e-12, "every point has a part");
    }

    @Test
    void aPuppetPairOfTwoHundredThousandPointsPerPoseIsSampledEveryPixel() {
        LargeHull.Pose2D[] pair = LargeHull.puppetPair(200_000);
        for (LargeHull.Pose2D p : pair) {
            assertTrue(Math.abs(p.points.size() - 200_000) < 20_000, "points " + p.points.size());
            assertEquals(1.0, Resolution.medianNearestNeighbourDistance(p.points), 1e-9);
        }
    }

    @Test
    void eachPartsTrueMotionCarriesItsOutlineOntoTheOtherPose() {
        LargeHull.Pose2D[] pair = LargeHull.puppetPair(4000);
        org.rigidparts.core.GridIndex index = new org.rigidparts.core.GridIndex(pair[1].points, 2);
        for (int part = 0; part < 10; part++) {
            org.rigidparts.core.RigidTransform m = pair[0].motionTo(pair[1], part);
            int on = 0, all = 0;
            for (int i = 0; i < pair[0].points.size(); i++) {
                if (pair[0].labels[i] == part + 1) {
                    double x = pair[0].points.x(i), y = pair[0].points.y(i);
                    on += index.anyWithin(m.applyX(x, y), m.applyY(x, y), 1.5) ? 1 : 0;
                    all++;
                }
            }
            // near the joints the outline differs between poses; the rest must land on the hull
            assertTrue(on >= 0.8 * all, "part " + (part + 1) + ": " + on + " of " + all);
        }
    }
}
