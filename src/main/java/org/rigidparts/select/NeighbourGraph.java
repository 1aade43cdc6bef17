package org.rigidparts.select;

import java.util.Arrays;
import org.rigidparts.core.IntList;
import org.rigidparts.core.Neighbourhoods;
import org.rigidparts.core.PointSet;

/**
 * The undirected graph the Potts term lives on: the points of both poses as
 * one node list (pose 1 first), each joined to its hull neighbours within
 * its own pose. Stored as an edge list and, for local moves, as adjacency
 * lists per node.
 */
final class NeighbourGraph {
    final int nodes;
    final int edges;
    final int[] a;
    final int[] b;
    final double[] w;
    /** Adjacency: the neighbours of node i are other[start[i] .. start[i + 1] - 1]. */
    final int[] start;
    final int[] other;
    final double[] otherWeight;
    /** Per node, the summed weight of its edges. */
    final double[] incident;

    NeighbourGraph(int nodes, int[] a, int[] b, double[] w) {
        this.nodes = nodes;
        this.edges = a.length;
        this.a = a;
        this.b = b;
        this.w = w;
        start = new int[nodes + 1];
        for (int m = 0; m < edges; m++) {
            start[a[m] + 1]++;
            start[b[m] + 1]++;
        }
        for (int i = 0; i < nodes; i++) {
            start[i + 1] += start[i];
        }
        other = new int[2 * edges];
        otherWeight = new double[2 * edges];
        incident = new double[nodes];
        for (int m = 0; m < edges; m++) {
            incident[a[m]] += w[m];
            incident[b[m]] += w[m];
        }
        int[] fill = Arrays.copyOf(start, nodes);
        for (int m = 0; m < edges; m++) {
            other[fill[a[m]]] = b[m];
            otherWeight[fill[a[m]]++] = w[m];
            other[fill[b[m]]] = a[m];
            otherWeight[fill[b[m]]++] = w[m];
        }
    }

    /**
     * Each point of both poses joined to its {@code k} nearest within
     * {@code radius} (an edge once, whichever end lists the other), every
     * edge of weight {@code weight}.
     */
    static NeighbourGraph of(PointSet pose1, PointSet pose2, int k, double radius, double weight) {
        IntList ea = new IntList(), eb = new IntList();
        add(Neighbourhoods.build(pose1, k, radius), pose1.size(), 0, ea, eb);
        add(Neighbourhoods.build(pose2, k, radius), pose2.size(), pose1.size(), ea, eb);
        double[] w = new double[ea.size()];
        Arrays.fill(w, weight);
        return new NeighbourGraph(pose1.size() + pose2.size(), ea.toArray(), eb.toArray(), w);
    }

    private static void add(Neighbourhoods nb, int n, int offset, IntList ea, IntList eb) {
        for (int i = 0; i < n; i++) {
            for (int m = 0; m < nb.count(i); m++) {
                int j = nb.neighbour(i, m);
                if (i < j || !lists(nb, j, i)) {
                    ea.add(offset + i);
                    eb.add(offset + j);
                }
            }
        }
    }

    private static boolean lists(Neighbourhoods nb, int i, int j) {
        for (int m = 0; m < nb.count(i); m++) {
            if (nb.neighbour(i, m) == j) {
                return true;
            }
        }
        return false;
    }
}
