package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

import org.junit.jupiter.api.Test;

class MemoKeyTest {
    @Test
    void keysWithTheSameContentAreEqualAndLaterChangesDoNotReachThem() {
        int[] a = {1, 4, 9};
        RigidTransform m = new RigidTransform(0.3, 5, -2);
        MemoKey k1 = MemoKey.of(new int[][] {a, {2}}, m, 7.5);
        a[0] = 99; // the caller reuses its array
        MemoKey k2 = MemoKey.of(new int[][] {{1, 4, 9}, {2}}, new RigidTransform(0.3, 5, -2), 7.5);
        assertEquals(k1, k2);
        assertEquals(k1.hashCode(), k2.hashCode());
    }

    @Test
    void anyDifferenceMakesAnotherKey() {
        RigidTransform m = new RigidTransform(0.3, 5, -2);
        MemoKey k = MemoKey.of(new int[][] {{1, 4, 9}}, m, 7.5);
        assertNotEquals(k, MemoKey.of(new int[][] {{1, 4, 8}}, m, 7.5));
        assertNotEquals(k, MemoKey.of(new int[][] {{1, 4, 9}, {}}, m, 7.5));
        assertNotEquals(k, MemoKey.of(new int[][] {{1, 4, 9}}, m, Math.nextUp(7.5)));
        assertNotEquals(k, MemoKey.of(new int[][] {{1, 4, 9}}, new RigidTransform(0.3, 5, Math.nextUp(-2.0)), 7.5));
        // the numbers are compared bit for bit, as the step would see them
        assertNotEquals(new MemoKey(new int[0][], 0.0), new MemoKey(new int[0][], -0.0));
        assertEquals(new MemoKey(new int[0][], Double.NaN), new MemoKey(new int[0][], Double.NaN));
    }
}
