package org.rigidparts.generate;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** Each shape family gives what its name says, and covers its joint. */
class PartShapesTest {
    private static int[] painted(PartShape s, int side) {
        int[] owner = new int[side * side];
        s.paint(owner, side, side, 1, new double[] {1, 0, side / 4.0, side / 2.0, 0});
        return owner;
    }

    /** The sign of each turn of the outline: all alike for a convex polygon. */
    private static boolean convex(Polygon p) {
        int n = p.corners(), pos = 0, neg = 0;
        for (int k = 0; k < n; k++) {
            double[] a = p.corner(k), b = p.corner((k + 1) % n), c = p.corner((k + 2) % n);
            double cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
            pos += cross > 1e-9 ? 1 : 0;
            neg += cross < -1e-9 ? 1 : 0;
        }
        return pos == 0 || neg == 0;
    }

    @Test
    void everyFamilyReachesBackIntoItsJointsDiscAndStaysWithinItsBone() {
        Random rng = new Random(2);
        for (PartShapes.Family f : PartShapes.Family.values()) {
            for (int k = 0; k < 20; k++) {
                double length = 30 + 60 * rng.nextDouble(), width = 8 + 20 * rng.nextDouble();
                PartShape s = PartShapes.sample(f, rng, length, width);
                int side = 4 * (int) Math.ceil(length + width) + 4;
                int[] owner = painted(s, side);
                // the joint sits at (side / 4, side / 2); its disc is at least a fifth of the width across
                int jx = side / 4, jy = side / 2, r = (int) Math.ceil(0.2 * width) + 1;
                boolean near = false;
                for (int dy = -r; dy <= r; dy++) {
                    for (int dx = -r; dx <= r; dx++) {
                        near |= dx * dx + dy * dy <= r * r && owner[(jy + dy) * side + jx + dx] == 1;
                    }
                }
                assertTrue(near, f + " does not reach back to its joint");
                assertTrue(s.reach() <= length + width, f + " reaches " + s.reach() + " past its bone " + length);
            }
        }
    }

    @Test
    void rodsAreAtLeastEightTimesAsLongAsWide() {
        Random rng = new Random(3);
        for (int k = 0; k < 20; k++) {
            Polygon rod = (Polygon) PartShapes.sample(PartShapes.Family.ROD, rng, 80, 30);
            double minY = 0, maxY = 0, minX = 0, maxX = 0;
            for (int c = 0; c < rod.corners(); c++) {
                minX = Math.min(minX, rod.corner(c)[0]);
                maxX = Math.max(maxX, rod.corner(c)[0]);
                minY = Math.min(minY, rod.corner(c)[1]);
                maxY = Math.max(maxY, rod.corner(c)[1]);
            }
            assertTrue((maxX - minX) / (maxY - minY) >= 8, "aspect " + (maxX - minX) / (maxY - minY));
        }
    }

    @Test
    void convexPolygonsAreConvexAndConcaveOnesAreNot() {
        Random rng = new Random(4);
        for (int k = 0; k < 50; k++) {
            Polygon convex = (Polygon) PartShapes.sample(PartShapes.Family.CONVEX_POLYGON, rng, 60, 20);
            assertTrue(convex.corners() >= 3 && convex.corners() <= 8, "corners " + convex.corners());
            assertTrue(convex(convex), "a convex polygon turned both ways");
            Polygon concave = (Polygon) PartShapes.sample(PartShapes.Family.CONCAVE_POLYGON, rng, 60, 20);
            assertTrue(concave.corners() >= 5 && concave.corners() <= 8, "corners " + concave.corners());
            assertTrue(!convex(concave), "a concave polygon is convex");
        }
    }

    @Test
    void aTaperNarrowsAndANearSymmetricPartDiffersFromItsMirrorOnlyByItsNotch() {
        Polygon taper = PartShapes.tapered(0, 100, 20, 8);
        double[] first = taper.corner(0), last = taper.corner(taper.corners() - 1);
        assertEquals(20, last[1] - first[1], 1e-9);
        double far = 0;
        for (int c = 0; c < taper.corners(); c++) {
            if (taper.corner(c)[0] > 95) {
                far = Math.max(far, Math.abs(taper.corner(c)[1]));
            }
        }
        assertTrue(far < 4 + 1e-9, "width at the end " + 2 * far);

        Polygon notched = PartShapes.nearSymmetric(new Random(5), 0, 100, 20);
        // the notch: a quarter of the width deep and 8 % of the length wide, 2 % of the area
        assertEquals(100 * 20 - 0.5 * 8 * 5, notched.doubleArea() / 2, 1e-9);
    }
}
