package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

import org.junit.jupiter.api.Test;

class RegionGrowingTest {
    /** Three lines of points 2 px apart: 30, 10 and 1 points, far from each other. */
    private static PointSet threeClusters() {
        double[] x = new double[41], y = new double[41];
        int k = 0;
        for (int i = 0; i < 30; i++, k++) {
            x[k] = 2 * i;
            y[k] = 0;
        }
        for (int i = 0; i < 10; i++, k++) {
            x[k] = 2 * i;
            y[k] = 100;
        }
        x[k] = 300;
        y[k] = 300;
        return new PointSet(x, y);
    }

    @Test
    void findsKnownClusters() {
        RegionGrowing.Components c = RegionGrowing.grow(threeClusters(), 2.5);
        assertEquals(3, c.count());
        assertEquals(30, c.size(0));
        assertEquals(10, c.size(1));
        assertEquals(1, c.size(2));
        assertEquals(0, c.largest());
        assertEquals(c.componentOf(0), c.componentOf(29));
        assertNotEquals(c.componentOf(0), c.componentOf(30));
    }

    @Test
    void tooSmallARadiusSplitsEveryPoint() {
        assertEquals(41, RegionGrowing.grow(threeClusters(), 1.5).count());
    }

    @Test
    void noiseFilterKeepsEveryLargeCluster() {
        PointSet p = threeClusters();
        int[] kept = NoiseFilter.keep(p, 2.5, 0.2);
        assertEquals(40, kept.length); // the 10-point cluster is a third of the largest
        assertEquals(30, NoiseFilter.keep(p, 2.5, 0.5).length);
        int[] all = new int[41];
        for (int i = 0; i < 41; i++) {
            all[i] = i;
        }
        assertArrayEquals(all, NoiseFilter.keep(p, 2.5, 0));
    }

    @Test
    void resolutionIsTheMedianNearestNeighbourDistance() {
        assertEquals(2.0, Resolution.medianNearestNeighbourDistance(threeClusters()), 1e-12);
    }
}
