package org.rigidparts.core;

import java.util.Arrays;

/** A growable list of primitive ints, to keep hot loops free of boxing. */
public final class IntList {
    private int[] data;
    private int size;

    public IntList() {
        this(16);
    }

    public IntList(int capacity) {
        data = new int[Math.max(1, capacity)];
    }

    public void add(int v) {
        if (size == data.length) {
            data = Arrays.copyOf(data, data.length * 2);
        }
        data[size++] = v;
    }

    public void addAll(int[] values) {
        for (int v : values) {
            add(v);
        }
    }

    public int get(int i) {
        if (i >= size) {
            throw new IndexOutOfBoundsException(i + " >= " + size);
        }
        return data[i];
    }

    public int size() {
        return size;
    }

    public boolean isEmpty() {
        return size == 0;
    }

    public void clear() {
        size = 0;
    }

    public int[] toArray() {
        return Arrays.copyOf(data, size);
    }

    /** The indices i, ascending, at which {@code values[i] == value}: the points with one label, say. */
    public static int[] indicesOf(int[] values, int value) {
        IntList out = new IntList();
        for (int i = 0; i < values.length; i++) {
            if (values[i] == value) {
                out.add(i);
            }
        }
        return out.toArray();
    }

    /** 0, 1, ..., n - 1: every index of a set of n points. */
    public static int[] range(int n) {
        int[] a = new int[n];
        for (int i = 0; i < n; i++) {
            a[i] = i;
        }
        return a;
    }
}
