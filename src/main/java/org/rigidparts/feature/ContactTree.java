package org.rigidparts.feature;

import java.util.ArrayList;
import java.util.List;
import org.rigidparts.core.GridIndex;
import org.rigidparts.core.IntList;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.refine.GlobalRefinement;

/**
 * Joints by contact (our addition): the links of a segmentation completed
 * to a spanning tree over its touching parts. Every part of an articulated
 * object hangs on the rest by a joint; where no discovery says which (a
 * part found by a RANSAC restart, or a fused segmentation), the touching
 * part whose motion agrees best with it somewhere along their contact is
 * the likeliest neighbour across a joint.
 */
final class ContactTree {
    private ContactTree() {
    }

    /**
     * Completes {@code links} ({parent, child} among the result's labels)
     * to a spanning tree over the parts that touch in pose 1, taking first
     * the touching pairs whose motions agree best somewhere along their
     * contact, where a joint would be (Kruskal's order). Each new link is
     * oriented away from the part with the most points and appended, with
     * its contact point {x1, y1, x1, y1} appended to {@code at}.
     */
    static void complete(PointSet o1, GlobalRefinement.Result res, double adjacency, List<int[]> links,
            List<double[]> at) {
        int parts = res.partCount();
        if (parts == 0) {
            return;
        }
        int[][] members = new int[parts + 1][];
        for (int k = 1; k <= parts; k++) {
            members[k] = IntList.indicesOf(res.labels1, k);
        }
        // {disagreement, a, b, x, y} for each touching pair a < b
        List<double[]> pairs = new ArrayList<>();
        for (int b = 1; b <= parts; b++) {
            if (members[b].length == 0) {
                continue;
            }
            GridIndex ib = new GridIndex(o1.subset(members[b]), Math.max(1.0, adjacency));
            for (int a = 1; a <= parts; a++) {
                if (a == b) {
                    continue;
                }
                RigidTransform ta = res.motions[a], tb = res.motions[b];
                for (int i : members[a]) {
                    double x = o1.x(i), y = o1.y(i);
                    if (!ib.anyWithin(x, y, adjacency)) {
                        continue;
                    }
                    double d = Math.hypot(ta.applyX(x, y) - tb.applyX(x, y), ta.applyY(x, y) - tb.applyY(x, y));
                    pairs.add(new double[] {d, Math.min(a, b), Math.max(a, b), x, y});
                }
            }
        }
        pairs.sort((p, q) -> Double.compare(p[0], q[0]));
        int[] root = new int[parts + 1];
        for (int k = 0; k <= parts; k++) {
            root[k] = k;
        }
        // the tree's edges, {other part, x, y, 1 for a new one}; the links given come first
        List<List<double[]>> edges = new ArrayList<>();
        for (int k = 0; k <= parts; k++) {
            edges.add(new ArrayList<>());
        }
        for (int[] l : links) {
            int ra = find(root, l[0]), rb = find(root, l[1]);
            if (l[0] > 0 && l[1] > 0 && ra != rb) {
                root[ra] = rb;
                edges.get(l[0]).add(new double[] {l[1], 0, 0, 0});
                edges.get(l[1]).add(new double[] {l[0], 0, 0, 0});
            }
        }
        for (double[] p : pairs) {
            int a = (int) p[1], b = (int) p[2], ra = find(root, a), rb = find(root, b);
            if (ra != rb) {
                root[ra] = rb;
                edges.get(a).add(new double[] {b, p[3], p[4], 1});
                edges.get(b).add(new double[] {a, p[3], p[4], 1});
            }
        }
        // orient the new links away from the largest part
        int largest = 1;
        for (int k = 1; k <= parts; k++) {
            largest = members[k].length > members[largest].length ? k : largest;
        }
        boolean[] visited = new boolean[parts + 1];
        java.util.ArrayDeque<Integer> queue = new java.util.ArrayDeque<>();
        for (int start = 0; start <= parts; start++) {
            int first = start == 0 ? largest : start;
            if (first == 0 || visited[first]) {
                continue;
            }
            visited[first] = true;
            queue.add(first);
            while (!queue.isEmpty()) {
                int u = queue.poll();
                for (double[] e : edges.get(u)) {
                    int v = (int) e[0];
                    if (!visited[v]) {
                        visited[v] = true;
                        if (e[3] > 0) {
                            links.add(new int[] {u, v});
                            at.add(new double[] {e[1], e[2], e[1], e[2]});
                        }
                        queue.add(v);
                    }
                }
            }
        }
    }

    private static int find(int[] root, int k) {
        while (root[k] != k) {
            root[k] = root[root[k]];
            k = root[k];
        }
        return k;
    }
}
