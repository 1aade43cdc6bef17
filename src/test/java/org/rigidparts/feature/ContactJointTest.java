package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.GridIndex;
import org.rigidparts.core.IntList;
import org.rigidparts.core.PointSet;

class ContactJointTest {
    /** A body's lower edge, open where two limbs 20 px wide hang from it at x = 50 and x = 150. */
    private static PointSet body() {
        IntList xs = new IntList();
        for (int x = 0; x <= 200; x++) {
            if ((x > 40 && x < 60) || (x > 140 && x < 160)) {
                continue;
            }
            xs.add(x);
        }
        double[] x = new double[xs.size()], y = new double[xs.size()];
        for (int k = 0; k < x.length; k++) {
            x[k] = xs.get(k);
        }
        return new PointSet(x, y);
    }

    /** Both limbs' sides, joined at their feet: one cluster that touches the body at two places. */
    private static PointSet twoLimbs() {
        int n = 4 * 80 + 121;
        double[] x = new double[n], y = new double[n];
        int k = 0;
        for (int side : new int[] {40, 60, 140, 160}) {
            for (int h = 1; h <= 80; h++) {
                x[k] = side;
                y[k++] = h;
            }
        }
        for (int f = 40; f <= 160; f++) {
            x[k] = f;
            y[k++] = 81;
        }
        return new PointSet(x, y);
    }

    @Test
    void theMeanContactLiesBetweenTheLimbs() {
        PointSet body = body();
        double[] j = ContactJoint.estimate(twoLimbs(), body, new GridIndex(body, 2), 2);
        assertEquals(100, j[0], 1e-9);
        assertEquals(8, j[2], 0);
    }

    @Test
    void eachLimbGetsItsOwnPlace() {
        PointSet body = body();
        List<double[]> sites = ContactJoint.sites(twoLimbs(), body, new GridIndex(body, 2), 2, 30);
        assertEquals(2, sites.size());
        double[] left = sites.get(0)[0] < sites.get(1)[0] ? sites.get(0) : sites.get(1);
        double[] right = left == sites.get(0) ? sites.get(1) : sites.get(0);
        assertEquals(50, left[0], 1e-9);
        assertEquals(150, right[0], 1e-9);
        assertEquals(4, left[2], 0);
        assertTrue(left[1] > 0 && left[1] < 2);
    }

    @Test
    void aShortLinkSplitsTheSidesOfOneLimb() {
        PointSet body = body();
        assertEquals(4, ContactJoint.sites(twoLimbs(), body, new GridIndex(body, 2), 2, 10).size());
    }

    @Test
    void noContactGivesNoPlace() {
        PointSet body = body();
        PointSet far = new PointSet(new double[] {0, 1}, new double[] {50, 50});
        assertTrue(ContactJoint.sites(far, body, new GridIndex(body, 2), 2, 30).isEmpty());
        assertNull(ContactJoint.estimate(far, body, new GridIndex(body, 2), 2));
    }
}
