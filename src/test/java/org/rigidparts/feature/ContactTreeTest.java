package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.refine.GlobalRefinement;

/**
 * The joints of a fused segmentation, linked by contact: a chain of three
 * bars, the first the longest, the second turned about its joint with the
 * first and the third about its joint with the second.
 */
class ContactTreeTest {
    @Test
    void aChainIsLinkedEndToEndFromItsLargestPart() {
        double[] ends = {0, 160, 260, 360};
        double[] x = new double[3000], y = new double[3000];
        int[] truth = new int[3000];
        int n = 0;
        for (int bar = 1; bar <= 3; bar++) {
            for (double px = ends[bar - 1]; px < ends[bar]; px++) {
                for (double py : new double[] {-10, 10}) {
                    x[n] = px;
                    y[n] = py;
                    truth[n++] = bar;
                }
            }
        }
        x = java.util.Arrays.copyOf(x, n);
        y = java.util.Arrays.copyOf(y, n);
        truth = java.util.Arrays.copyOf(truth, n);
        RigidTransform[] motions = {null, RigidTransform.IDENTITY,
                RigidTransform.rotationAbout(Math.toRadians(25), 160, 0), null};
        motions[3] = motions[2].after(RigidTransform.rotationAbout(Math.toRadians(-40), 260, 0));
        double[] x2 = new double[n], y2 = new double[n];
        for (int i = 0; i < n; i++) {
            x2[i] = motions[truth[i]].applyX(x[i], y[i]);
            y2[i] = motions[truth[i]].applyY(x[i], y[i]);
        }
        PointSet p1 = new PointSet(x, y), p2 = new PointSet(x2, y2);
        GlobalRefinement.Result res = new GlobalRefinement(p1, p2, 1.5, 2.0, 3.0, 0.5, 5, 10, 10, 0)
                .refine(truth, truth, motions);
        assertEquals(3, res.partCount());
        List<int[]> links = new ArrayList<>();
        List<double[]> at = new ArrayList<>();
        ContactTree.complete(p1, res, 4.0, links, at);
        assertEquals(2, links.size());
        // from the longest bar outwards, each link at the contact where the two motions agree
        assertArrayEquals(new int[] {1, 2}, links.get(0));
        assertArrayEquals(new int[] {2, 3}, links.get(1));
        assertEquals(160, at.get(0)[0], 2.0);
        assertEquals(260, at.get(1)[0], 2.0);
    }
}
