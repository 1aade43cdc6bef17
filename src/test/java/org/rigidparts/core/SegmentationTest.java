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

    @Test
    void aShareNotMeasuredSaysNothing() {
        Segmentation none = withShare(Double.NaN);
        assertTrue(none.reliable());
        assertEquals("", none.confidenceNote());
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
