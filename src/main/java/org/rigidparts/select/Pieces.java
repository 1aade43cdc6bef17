package org.rigidparts.select;

import java.util.Arrays;
import org.rigidparts.core.IntList;
import org.rigidparts.core.PointSet;

/**
 * How many separate pieces each label holds. A rigid part is one piece of
 * the object; one motion that explains two limbs far apart (two legs that
 * turn alike) is two parts, and should pay for two. Pieces are counted on a
 * grid of cells a limb wide: a label's occupied cells that touch (8-connected)
 * form one piece, so gaps up to about a limb's width, where another part's
 * limb leaves the body's outline, do not split it. A piece counts only with
 * the fewest points of a part; a label is as many parts as it has pieces in
 * the pose where it has fewer (occlusion may split a part in one pose).
 */
final class Pieces {
    private final int n1;
    /** Per node, its cell in its own pose's grid. */
    private final int[] cell;
    private final int[] cols = new int[2];
    private final int[] rows = new int[2];
    private final int[] least = new int[2];

    Pieces(PointSet pose1, PointSet pose2, double width, int minPart1, int minPart2) {
        n1 = pose1.size();
        least[0] = minPart1;
        least[1] = minPart2;
        cell = new int[n1 + pose2.size()];
        place(pose1, width, 0, 0);
        place(pose2, width, 1, n1);
    }

    private void place(PointSet p, double width, int pose, int offset) {
        double[] b = p.bounds();
        cols[pose] = Math.max(1, (int) Math.floor((b[2] - b[0]) / width) + 1);
        rows[pose] = Math.max(1, (int) Math.floor((b[3] - b[1]) / width) + 1);
        for (int i = 0; i < p.size(); i++) {
            int cx = (int) Math.floor((p.x(i) - b[0]) / width), cy = (int) Math.floor((p.y(i) - b[1]) / width);
            cell[offset + i] = cy * cols[pose] + cx;
        }
    }

    /** The pieces beyond one per label, summed over labels 1 .. labels - 1. */
    int extra(int[] label, int labels) {
        int total = 0;
        for (int f = 1; f < labels; f++) {
            total += extraOf(label, f, -1);
        }
        return total;
    }

    /** The pieces of label f beyond its first. */
    int extraOf(int[] label, int f) {
        return extraOf(label, f, -1);
    }

    /** The pieces of labels f and g (-1 for none) as one, beyond the first: what a merge of the two pays for. */
    int extraOf(int[] label, int f, int g) {
        return Math.max(0, Math.min(pieces(label, f, g, 0).length, pieces(label, f, g, 1).length) - 1);
    }

    /** The pose-1 pieces of label f with the fewest points of a part, each as its nodes, the largest first. */
    int[][] pose1Pieces(int[] label, int f) {
        return pieces(label, f, -1, 0);
    }

    /** The pieces in one pose (0 or 1) of the nodes labelled f or g, big enough to count. */
    private int[][] pieces(int[] label, int f, int g, int pose) {
        int from = pose == 0 ? 0 : n1, to = pose == 0 ? n1 : label.length, w = cols[pose], h = rows[pose];
        int[] held = new int[w * h];
        boolean any = false;
        for (int i = from; i < to; i++) {
            if (label[i] == f || label[i] == g) {
                held[cell[i]]++;
                any = true;
            }
        }
        if (!any) {
            return new int[0][];
        }
        // flood fill the occupied cells, numbering pieces 1, 2, ...
        int[] piece = new int[w * h], stack = new int[w * h];
        IntList sizes = new IntList();
        sizes.add(0);
        for (int c = 0; c < held.length; c++) {
            if (held[c] == 0 || piece[c] != 0) {
                continue;
            }
            int id = sizes.size(), size = 0, top = 0;
            stack[top++] = c;
            piece[c] = id;
            while (top > 0) {
                int at = stack[--top], x = at % w, y = at / w;
                size += held[at];
                for (int ny = Math.max(0, y - 1); ny <= Math.min(h - 1, y + 1); ny++) {
                    for (int nx = Math.max(0, x - 1); nx <= Math.min(w - 1, x + 1); nx++) {
                        int next = ny * w + nx;
                        if (held[next] > 0 && piece[next] == 0) {
                            piece[next] = id;
                            stack[top++] = next;
                        }
                    }
                }
            }
            sizes.add(size);
        }
        IntList[] nodes = new IntList[sizes.size()];
        int big = 0;
        for (int q = 1; q < sizes.size(); q++) {
            if (sizes.get(q) >= least[pose]) {
                nodes[q] = new IntList();
                big++;
            }
        }
        for (int i = from; i < to; i++) {
            if ((label[i] == f || label[i] == g) && nodes[piece[cell[i]]] != null) {
                nodes[piece[cell[i]]].add(i);
            }
        }
        int[][] out = new int[big][];
        int k = 0;
        for (IntList q : nodes) {
            if (q != null) {
                out[k++] = q.toArray();
            }
        }
        Arrays.sort(out, (x, y) -> Integer.compare(y.length, x.length));
        return out;
    }
}
