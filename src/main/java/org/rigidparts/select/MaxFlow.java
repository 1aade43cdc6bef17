package org.rigidparts.select;

import java.util.Arrays;

/**
 * Maximum flow, hence minimum s-t cut, by Dinic's blocking flows on arrays.
 * Made for the binary graphs of an expansion move: one node per point, two
 * arcs per neighbour pair, a terminal arc per node. Capacities are doubles;
 * an arc with less than {@link #EPS} left counts as saturated.
 */
final class MaxFlow {
    static final double EPS = 1e-9;

    private final int nodes;
    private final int source;
    private final int sink;
    private int[] head;
    private int[] next;
    private int[] to;
    private double[] cap;
    private int arcs;
    private final int[] level;
    private final int[] cursor;
    private final int[] queue;
    /** The arcs of the path being followed: a path visits each level once. */
    private final int[] pathArcs;

    /** A graph of {@code n} inner nodes 0..n-1, plus a source and a sink. */
    MaxFlow(int n, int expectedPairs) {
        nodes = n + 2;
        source = n;
        sink = n + 1;
        head = new int[nodes];
        Arrays.fill(head, -1);
        int capacity = Math.max(16, 2 * expectedPairs + 2 * n);
        next = new int[capacity];
        to = new int[capacity];
        cap = new double[capacity];
        level = new int[nodes];
        cursor = new int[nodes];
        queue = new int[nodes];
        pathArcs = new int[nodes];
    }

    /** Capacity {@code toSink} is paid when node i ends on the source side, {@code fromSource} on the sink side. */
    void terminal(int i, double fromSource, double toSink) {
        if (fromSource > 0) {
            arcPair(source, i, fromSource, 0);
        }
        if (toSink > 0) {
            arcPair(i, sink, toSink, 0);
        }
    }

    /** Capacity {@code ab} is paid when a ends on the source side and b on the sink side; {@code ba} the other way. */
    void edge(int a, int b, double ab, double ba) {
        if (ab > 0 || ba > 0) {
            arcPair(a, b, ab, ba);
        }
    }

    private void arcPair(int a, int b, double ab, double ba) {
        if (arcs + 2 > to.length) {
            int m = 2 * to.length;
            next = Arrays.copyOf(next, m);
            to = Arrays.copyOf(to, m);
            cap = Arrays.copyOf(cap, m);
        }
        to[arcs] = b;
        cap[arcs] = ab;
        next[arcs] = head[a];
        head[a] = arcs++;
        to[arcs] = a;
        cap[arcs] = ba;
        next[arcs] = head[b];
        head[b] = arcs++;
    }

    /** Runs to the maximum flow and returns its value. */
    double solve() {
        double flow = 0;
        while (levels()) {
            System.arraycopy(head, 0, cursor, 0, nodes);
            double pushed;
            while ((pushed = push(source, Double.POSITIVE_INFINITY)) > EPS) {
                flow += pushed;
            }
        }
        return flow;
    }

    /** After {@link #solve}: whether inner node i ends on the source side of the minimum cut. */
    boolean sourceSide(int i) {
        return level[i] >= 0;
    }

    /** Breadth-first levels from the source over unsaturated arcs; whether the sink is reached. */
    private boolean levels() {
        Arrays.fill(level, -1);
        int qh = 0, qt = 0;
        queue[qt++] = source;
        level[source] = 0;
        while (qh < qt) {
            int u = queue[qh++];
            if (level[sink] >= 0 && level[u] >= level[sink]) {
                // nodes at the sink's depth or deeper lie on no shortest path to it
                break;
            }
            for (int a = head[u]; a >= 0; a = next[a]) {
                int v = to[a];
                if (level[v] < 0 && cap[a] > EPS) {
                    level[v] = level[u] + 1;
                    queue[qt++] = v;
                }
            }
        }
        return level[sink] >= 0;
    }

    /**
     * One augmenting path of the level graph, found depth-first without
     * recursion, so that long chains of hull points cannot overflow the stack.
     */
    private double push(int start, double limit) {
        int[] path = pathArcs;
        int depth = 0, u = start;
        while (true) {
            if (u == sink) {
                double f = limit;
                for (int k = 0; k < depth; k++) {
                    f = Math.min(f, cap[path[k]]);
                }
                for (int k = 0; k < depth; k++) {
                    cap[path[k]] -= f;
                    cap[path[k] ^ 1] += f;
                }
                return f;
            }
            int a = cursor[u];
            while (a >= 0 && (cap[a] <= EPS || level[to[a]] != level[u] + 1)) {
                a = next[a];
            }
            cursor[u] = a;
            if (a >= 0) {
                path[depth++] = a;
                u = to[a];
            } else {
                if (depth == 0) {
                    return 0;
                }
                // a dead end: no later path passes u in this phase
                level[u] = -2;
                int back = path[--depth];
                u = to[back ^ 1];
                cursor[u] = next[cursor[u]];
            }
        }
    }
}
