package org.rigidparts.core;

import java.util.Arrays;

/**
 * The inputs of a deterministic step, as a hash key for a memo of its
 * results: index arrays compared by content and numbers compared bit for
 * bit, the way the step itself sees them. The arrays are copied, so the key
 * stays valid when the caller reuses its own.
 */
public final class MemoKey {
    private final int[][] arrays;
    private final double[] values;
    private final int hash;

    public MemoKey(int[][] arrays, double... values) {
        this.arrays = new int[arrays.length][];
        for (int k = 0; k < arrays.length; k++) {
            this.arrays[k] = arrays[k].clone();
        }
        this.values = values.clone();
        this.hash = 31 * Arrays.deepHashCode(this.arrays) + Arrays.hashCode(this.values);
    }

    /** A key for a step that depends on some index arrays and a rigid motion, among other numbers. */
    public static MemoKey of(int[][] arrays, RigidTransform motion, double... more) {
        double[] v = Arrays.copyOf(more, more.length + 3);
        v[more.length] = motion.angle();
        v[more.length + 1] = motion.tx();
        v[more.length + 2] = motion.ty();
        return new MemoKey(arrays, v);
    }

    @Override
    public int hashCode() {
        return hash;
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof MemoKey)) {
            return false;
        }
        MemoKey k = (MemoKey) o;
        // Arrays.equals on doubles compares their bits: NaN equals NaN, 0.0 differs from -0.0
        return hash == k.hash && Arrays.equals(values, k.values) && Arrays.deepEquals(arrays, k.arrays);
    }
}
