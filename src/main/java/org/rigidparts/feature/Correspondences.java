package org.rigidparts.feature;

import org.rigidparts.core.IntList;

/** Point pairs (pose-1 index, pose-2 index) that are believed to show the same place on the object. */
public final class Correspondences {
    private final int[] source;
    private final int[] target;

    public Correspondences(int[] source, int[] target) {
        if (source.length != target.length) {
            throw new IllegalArgumentException("unequal lengths");
        }
        this.source = source.clone();
        this.target = target.clone();
    }

    static Correspondences of(IntList s, IntList t) {
        return new Correspondences(s.toArray(), t.toArray());
    }

    public int size() {
        return source.length;
    }

    public int source(int k) {
        return source[k];
    }

    public int target(int k) {
        return target[k];
    }
}
