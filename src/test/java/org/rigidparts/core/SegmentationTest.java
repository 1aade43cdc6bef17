package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Collections;
import org.junit.jupiter.api.Test;

class SegmentationTest {
    private static Segmentation withShare(double explained) {
        PointSet p = new PointSet(new double[] {0, 1}, new double[] {0, 0});
        return new Segmentation("feature", p, p, new int[] {1, 1}, new int[] {1, 1},
                Collections.<Part>emptyList(), Collections.<Joint>emptyList(), 1, 10,
                Collections.<String, Double>emptyMap(), explained);
    }

    @Test
    void aLowExplainedShareIsFlaggedAndSaidInTheSummary() {
        Segmentation low = withShare(0.71);
        assertFalse(low.reliable());
        assertEquals(", explained 71.0%: unreliable, check the result", low.confidenceNote());
        Segmentation high = withShare(0.96);
        assertTrue(high.reliable());
        assertEquals(", explained 96.0%", high.confidenceNote());
    }

    /** Two 50-point bars joined at (50, 0); in pose 2 the second has turned 90 degrees about the joint. */
    private static Segmentation hinge(RigidTransform second, boolean joint) {
        double[] x1 = new double[100], y1 = new double[100], x2 = new double[100], y2 = new double[100];
        int[] labels = new int[100];
        for (int i = 0; i < 50; i++) {
            x1[i] = i;
            x2[i] = i;
            x1[50 + i] = 50 + i;
            x2[50 + i] = 50;
            y2[50 + i] = i;
            labels[i] = 1;
            labels[50 + i] = 2;
        }
        java.util.List<Part> parts = java.util.Arrays.asList(new Part(1, 50, 50, RigidTransform.IDENTITY, 0),
                new Part(2, 50, 50, second, 0));
        java.util.List<Joint> joints = joint ? Collections.singletonList(new Joint(1, 1, 2, 50, 0, 50, 0))
                : Collections.<Joint>emptyList();
        return new Segmentation("linear", new PointSet(x1, y1), new PointSet(x2, y2), labels, labels, parts, joints,
                1, 20, Collections.<String, Double>emptyMap(), Double.NaN);
    }

    @Test
    void aMethodWithoutItsOwnShareIsMeasuredByItsPartsMotions() {
        RigidTransform turn = new RigidTransform(Math.PI / 2, 50, -50);
        Segmentation right = hinge(turn, true);
        assertEquals(1.0, right.confidence().part(1), 1e-12);
        assertEquals(1.0, right.confidence().part(2), 1e-12);
        assertEquals(1.0, right.explained(), 1e-12);
        assertTrue(right.reliable(), right.confidenceNote());
        assertEquals(", explained 100.0%", right.confidenceNote());
        // the second bar left where it was: only its points near the joint land on pose 2's hull
        Segmentation wrong = hinge(RigidTransform.IDENTITY, true);
        assertEquals(1.0, wrong.confidence().part(1), 1e-12);
        assertTrue(wrong.confidence().part(2) < 0.1, "part 2: " + wrong.confidence().part(2));
        assertFalse(wrong.reliable());
        // two parts and no joint: a set with no joint to the rest
        Segmentation apart = hinge(turn, false);
        assertEquals(1, apart.unlinkedSets());
        assertFalse(apart.reliable());
    }

    @Test
    void partsNoJointLinksAreFlaggedThoughTheShareIsHigh() {
        PointSet p = new PointSet(new double[] {0, 1}, new double[] {0, 0});
        Segmentation unlinked = new Segmentation("feature", p, p, new int[] {1, 2}, new int[] {1, 2},
                Collections.<Part>emptyList(), Collections.<Joint>emptyList(), 1, 10,
                Collections.<String, Double>emptyMap(), 0.96, 2);
        assertFalse(unlinked.reliable());
        assertEquals(2, unlinked.unlinkedSets());
        assertEquals(", explained 96.0%, 2 groups of parts without a joint to the rest: unreliable, check the result",
                unlinked.confidenceNote());
    }
}
