package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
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

    /**
     * A hole's rim inside a filled outline is part of the object however
     * small; a cluster of the same size outside it is noise.
     */
    @Test
    void noiseFilterKeepsWhatTheObjectEncloses() {
        java.util.List<double[]> pts = new java.util.ArrayList<>();
        circle(pts, 100, 100, 60, 377);  // the outline, about 1 px apart
        circle(pts, 110, 95, 5, 31);     // a hole's rim, 8 % of the outline
        circle(pts, 250, 100, 5, 31);    // the same ring outside: noise
        double[] x = new double[pts.size()], y = new double[pts.size()];
        for (int i = 0; i < x.length; i++) {
            x[i] = pts.get(i)[0];
            y[i] = pts.get(i)[1];
        }
        int[] kept = NoiseFilter.keep(new PointSet(x, y), 2.5, 0.2);
        assertEquals(377 + 31, kept.length);
        assertEquals(377 + 30, kept[kept.length - 1]);
    }

    private static void circle(java.util.List<double[]> pts, double cx, double cy, double r, int n) {
        for (int k = 0; k < n; k++) {
            double a = 2 * Math.PI * k / n;
            pts.add(new double[] {cx + r * Math.cos(a), cy + r * Math.sin(a)});
        }
    }

    @Test
    void resolutionIsTheMedianNearestNeighbourDistance() {
        assertEquals(2.0, Resolution.medianNearestNeighbourDistance(threeClusters()), 1e-12);
    }

    /**
     * The cell-by-cell components of some members, and the components grown
     * over links listed once (with and without a mask), are those of the
     * search with a mask of them, ids and all: random clustered sets, radii
     * from below the spacing to many spacings, and points placed exactly one
     * radius apart (the link is inclusive).
     */
    @Test
    void componentsOfMembersMatchTheMaskedSearch() {
        java.util.Random rng = new java.util.Random(7);
        for (int trial = 0; trial < 300; trial++) {
            int n = 1 + rng.nextInt(400);
            double[] x = new double[n], y = new double[n];
            for (int i = 0; i < n; i++) {
                // a few blobs, on whole pixels now and then so that exact distances occur
                double cx = 100 * rng.nextInt(4), cy = 100 * rng.nextInt(3);
                x[i] = cx + 30 * rng.nextGaussian();
                y[i] = cy + 30 * rng.nextGaussian();
                if (rng.nextBoolean()) {
                    x[i] = Math.rint(x[i]);
                    y[i] = Math.rint(y[i]);
                }
            }
            PointSet p = new PointSet(x, y);
            double radius = trial % 3 == 0 ? 1 + rng.nextInt(20) : 0.5 + 60 * rng.nextDouble();
            boolean[] mask = new boolean[n];
            IntList members = new IntList();
            for (int i = 0; i < n; i++) {
                mask[i] = rng.nextInt(3) > 0;
                if (mask[i]) {
                    members.add(i);
                }
            }
            GridIndex index = new GridIndex(p, radius);
            RegionGrowing.Components want = RegionGrowing.grow(p, index, radius, mask);
            assertSameComponents(want, RegionGrowing.ofMembers(p, members.toArray(), radius), n);
            RegionGrowing.Links links = RegionGrowing.Links.of(p, index, radius);
            assertSameComponents(want, RegionGrowing.grow(links, mask), n);
            assertSameComponents(RegionGrowing.grow(p, index, radius, null), RegionGrowing.grow(links, null), n);
            boolean[] consumed = mask.clone();
            int[] sizes = RegionGrowing.componentSizes(links, consumed);
            assertEquals(want.count(), sizes.length);
            for (int c = 0; c < sizes.length; c++) {
                assertEquals(want.size(c), sizes[c]);
            }
            for (boolean b : consumed) {
                assertFalse(b);
            }
        }
    }

    private static void assertSameComponents(RegionGrowing.Components want, RegionGrowing.Components got, int n) {
        assertEquals(want.count(), got.count());
        for (int i = 0; i < n; i++) {
            assertEquals(want.componentOf(i), got.componentOf(i));
        }
        for (int c = 0; c < want.count(); c++) {
            assertEquals(want.size(c), got.size(c));
        }
    }

    @Test
    void membersExactlyOneRadiusApartAreLinked() {
        // a chain 5 px apart, and diagonal steps of 3-4-5, all at the radius exactly
        PointSet p = new PointSet(new double[] {0, 5, 10, 13, 100}, new double[] {0, 0, 0, 4, 100});
        RegionGrowing.Components c = RegionGrowing.ofMembers(p, new int[] {0, 1, 2, 3, 4}, 5.0);
        assertEquals(2, c.count());
        assertEquals(4, c.size(0));
        assertEquals(1, c.componentOf(4));
    }
}
