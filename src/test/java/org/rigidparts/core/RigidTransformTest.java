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
}
