package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class RigidTransformTest {
    @Test
    void composeAndInvert() {
        RigidTransform a = new RigidTransform(0.7, 3, -2);
        RigidTransform b = new RigidTransform(-2.1, 10, 5);
        RigidTransform ab = b.after(a);
        double x = 4, y = 9;
        assertEquals(b.applyX(a.applyX(x, y), a.applyY(x, y)), ab.applyX(x, y), 1e-12);
        assertEquals(b.applyY(a.applyX(x, y), a.applyY(x, y)), ab.applyY(x, y), 1e-12);
        RigidTransform id = a.inverse().after(a);
        assertEquals(0, id.angle(), 1e-12);
        assertEquals(0, id.tx(), 1e-12);
        assertEquals(0, id.ty(), 1e-12);
    }

    @Test
    void rotationAboutAPivotKeepsThePivot() {
        RigidTransform r = RigidTransform.rotationAbout(1.2, 50, -7);
        assertEquals(50, r.applyX(50, -7), 1e-12);
        assertEquals(-7, r.applyY(50, -7), 1e-12);
    }

    @Test
    void anglesAreNormalised() {
        assertEquals(Math.PI, new RigidTransform(-Math.PI, 0, 0).angle(), 1e-12);
        assertEquals(-0.5, new RigidTransform(2 * Math.PI - 0.5, 0, 0).angle(), 1e-12);
    }

    @Test
    void theShortcutForOneTurnTooManyGivesTheRemaindersOwnAngle() {
        // normalizeAngle takes a full turn away by subtraction within +-7 rad; it must agree bit for
        // bit with the IEEE remainder it stands in for, edges included
        double[] edges = {Math.PI, -Math.PI, Math.nextUp(Math.PI), Math.nextDown(-Math.PI), 7.0, -7.0,
            Math.nextUp(7.0), Math.nextDown(-7.0), 3 * Math.PI, -3 * Math.PI, 2 * Math.PI, -2 * Math.PI};
        java.util.Random r = new java.util.Random(11);
        for (int k = 0; k < 200_000; k++) {
            double a = k < edges.length ? edges[k] : (2 * r.nextDouble() - 1) * 9;
            double expected = a > -Math.PI && a <= Math.PI ? a : Math.IEEEremainder(a, 2 * Math.PI);
            if (expected <= -Math.PI) {
                expected += 2 * Math.PI;
            }
            assertEquals(Double.doubleToLongBits(expected), Double.doubleToLongBits(RigidTransform.normalizeAngle(a)),
                    "angle " + a);
        }
    }
}
