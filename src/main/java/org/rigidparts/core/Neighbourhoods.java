package org.rigidparts.core;

import java.util.Arrays;

/**
 * For every point, its k nearest other points within a radius, nearest
 * first, stored flat (offsets into one int array) so that the stages that
 * use it (normals, FPFH, the refinement's smoothing) never box a point.
 */
public final class Neighbourhoods {
    private final int[] start;
    private final int[] items;
    private final double[] distance;

    private Neighbourhoods(int[] start, int[] items, double[] distance) {
        this.start = start;
        this.items = items;
        this.distance = distance;
    }

    /**
     * @param k most neighbours per point, or {@code Integer.MAX_VALUE} for all within the radius
     * @param radius largest neighbour distance, px, or infinity for the plain k nearest
     */
    public static Neighbourhoods build(PointSet p, int k, double radius) {
        int n = p.size();
        if (Double.isInfinite(radius)) {
            radius = kNearestRadius(p, k);
        }
        GridIndex index = new GridIndex(p, Math.max(1.0, radius));
        int[] start = new int[n + 1];
        IntList all = new IntList(n * Math.min(k, 16));
        double[] dist = new double[16];
        int total = 0;
        IntList found = new IntList();
        for (int i = 0; i < n; i++) {
            found.clear();
            final int self = i;
            index.forEachWithin(p.x(i), p.y(i), radius, j -> {
                if (j != self) {
                    found.add(j);
                }
            });
            int[] f = found.toArray();
            double[] d = new double[f.length];
            for (int m = 0; m < f.length; m++) {
                d[m] = Lengths.of(p.x(f[m]) - p.x(i), p.y(f[m]) - p.y(i));
            }
            int[] slots = sortedSlots(d, f);
            int take = Math.min(k, f.length);
            if (dist.length < total + take) {
                dist = Arrays.copyOf(dist, Math.max(2 * dist.length, total + take));
            }
            for (int m = 0; m < take; m++) {
                all.add(f[slots[m]]);
                dist[total + m] = d[slots[m]];
            }
            total += take;
            start[i + 1] = total;
        }
        return new Neighbourhoods(start, all.toArray(), Arrays.copyOf(dist, total));
    }

    /** Slots of {@code d} in ascending order of distance, ties by point index. */
    private static int[] sortedSlots(double[] d, int[] idx) {
        int n = d.length;
        int[] slots = new int[n];
        for (int i = 0; i < n; i++) {
            slots[i] = i;
        }
        // insertion sort: neighbourhoods are small
        for (int i = 1; i < n; i++) {
            int s = slots[i];
            int j = i - 1;
            while (j >= 0 && (d[slots[j]] > d[s] || (d[slots[j]] == d[s] && idx[slots[j]] > idx[s]))) {
                slots[j + 1] = slots[j];
                j--;
            }
            slots[j + 1] = s;
        }
        return slots;
    }

    /** A radius that holds at least k neighbours of every point: the largest k-th neighbour distance. */
    private static double kNearestRadius(PointSet p, int k) {
        int n = p.size();
        if (n <= 1) {
            return 1;
        }
        int kk = Math.min(k, n - 1);
        GridIndex index = GridIndex.withDefaultCells(p);
        double r = 1;
        for (int i = 0; i < n; i++) {
            // grow a search radius until it holds kk neighbours
            double rad = index.cellSize();
            while (true) {
                final int[] c = {0};
                final int self = i;
                index.forEachWithin(p.x(i), p.y(i), rad, j -> {
                    if (j != self) {
                        c[0]++;
                    }
                });
                if (c[0] >= kk) {
                    break;
                }
                rad *= 2;
            }
            r = Math.max(r, rad);
        }
        return r;
    }

    public int count(int i) {
        return start[i + 1] - start[i];
    }

    /** The m-th nearest neighbour of point i. */
    public int neighbour(int i, int m) {
        return items[start[i] + m];
    }

    public double distance(int i, int m) {
        return distance[start[i] + m];
    }
}
