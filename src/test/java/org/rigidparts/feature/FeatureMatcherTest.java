package org.rigidparts.feature;

import org.rigidparts.core.Neighbourhoods;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

class FeatureMatcherTest {
    @Test
    void rotatedCopyMatchesItselfAtSalientPoints() {
        PointSet p = Shapes.blob(400);
        PointSet q = Shapes.moved(p, new RigidTransform(Math.toRadians(-128), 300, 90));
        HistogramLayout layout = HistogramLayout.JOINT;
        double[] a = descriptors(p, layout), b = descriptors(q, layout);
        int bins = layout.bins(5);
        int[] all = new int[p.size()];
        for (int i = 0; i < all.length; i++) {
            all[i] = i;
        }
        for (HistogramDistance d : HistogramDistance.values()) {
            int[] salient = FeatureMatcher.unique(a, all, bins, d);
            Correspondences cs = FeatureMatcher.reciprocal(a, salient, b, all, bins, d);
            int identity = 0;
            for (int k = 0; k < cs.size(); k++) {
                // the same place on the curve, give or take a neighbour
                identity += Math.abs(cs.source(k) - cs.target(k)) <= 1 ? 1 : 0;
            }
            assertTrue(cs.size() >= 10, d + ": " + cs.size() + " matches");
            assertTrue(identity >= 0.9 * cs.size(), d + ": " + identity + " of " + cs.size());
        }
    }

    private static double[] descriptors(PointSet p, HistogramLayout layout) {
        Normals n = Normals.estimate(p, Neighbourhoods.build(p, Integer.MAX_VALUE, 6));
        return Fpfh.compute(p, n, false, Neighbourhoods.build(p, Integer.MAX_VALUE, 20), layout, 5);
    }
}
