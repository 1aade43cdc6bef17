package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

class OverlapTest {
    /**
     * The mask with a floor is null exactly when fewer points than the floor
     * are within, and otherwise the mask without one: with and without the
     * target's distance raster, for motions near and far from the truth.
     */
    @Test
    void aMaskWithAFloorIsNullBelowItAndTheSameMaskAbove() {
        PointSet p = Shapes.blob(400);
        RigidTransform truth = new RigidTransform(0.4, 12, -7);
        PointSet q = Shapes.moved(p, truth);
        int[] all = new int[q.size()];
        for (int i = 0; i < all.length; i++) {
            all[i] = i;
        }
        double tau = 2.0;
        Random r = new Random(17);
        int nulls = 0, masks = 0;
        for (boolean raster : new boolean[] {false, true}) {
            Subset dst = new Subset(q, all, 4);
            if (raster) {
                dst.bound(tau);
            }
            for (int k = 0; k < 200; k++) {
                // near the truth for some motions (many points within), far for the rest
                double spread = k % 2 == 0 ? 0.02 : 0.5;
                RigidTransform t = new RigidTransform(truth.angle() + spread * r.nextGaussian(),
                        truth.tx() + 40 * spread * r.nextGaussian(), truth.ty() + 40 * spread * r.nextGaussian());
                boolean[] full = Overlap.within(p, t, dst, tau);
                int count = 0;
                for (boolean b : full) {
                    count += b ? 1 : 0;
                }
                double needed = r.nextInt(p.size() + 1);
                boolean[] floored = Overlap.within(p, t, dst, tau, needed);
                if (count < needed) {
                    assertNull(floored, "below the floor");
                    nulls++;
                } else {
                    assertArrayEquals(full, floored);
                    masks++;
                }
                assertArrayEquals(full, Overlap.within(p, t, dst, tau, count)); // exactly at the floor
            }
        }
        assertEquals(400, nulls + masks);
        // both outcomes were met, or the test would prove little
        assertTrue(nulls > 20 && masks > 20, nulls + " nulls, " + masks + " masks");
    }
}
