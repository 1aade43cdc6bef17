package org.rigidparts.core;

/**
 * Evenly spread subsets of a point set, for working on a dense hull at a
 * coarser spacing. Greedy Poisson-disc selection in input order: a point is
 * kept when no kept point lies closer than the spacing. Every point then lies
 * within the spacing of a kept one, and no two kept points are closer, so the
 * subset samples the hull like a tracing at that spacing. Linear time with a
 * grid over the kept points; deterministic.
 */
public final class Thinning {
    private Thinning() {
    }

    /** Indices, ascending, of the kept points at {@code spacing} px. */
    public static int[] poissonDisc(PointSet p, double spacing) {
        int n = p.size();
        if (n == 0 || !(spacing > 0)) {
            return IntList.range(n);
        }
        double[] b = p.bounds();
        // at most ~4n cells, however small the spacing; a cell of at least the spacing
        // means only the 3 x 3 cells around a point can hold a kept point too close to it
        double area = Math.max(1.0, (b[2] - b[0] + 1) * (b[3] - b[1] + 1));
        double cell = Math.max(spacing, Math.sqrt(area / (4.0 * n)));
        int nx = (int) Math.floor((b[2] - b[0]) / cell) + 1, ny = (int) Math.floor((b[3] - b[1]) / cell) + 1;
        int[] head = new int[nx * ny];
        java.util.Arrays.fill(head, -1);
        int[] next = new int[n];
        double s2 = spacing * spacing;
        IntList kept = new IntList();
        for (int i = 0; i < n; i++) {
            double x = p.x(i), y = p.y(i);
            int cx = (int) Math.floor((x - b[0]) / cell), cy = (int) Math.floor((y - b[1]) / cell);
            boolean free = true;
            for (int gy = Math.max(0, cy - 1); gy <= Math.min(ny - 1, cy + 1) && free; gy++) {
                for (int gx = Math.max(0, cx - 1); gx <= Math.min(nx - 1, cx + 1) && free; gx++) {
                    for (int k = head[gy * nx + gx]; k >= 0; k = next[k]) {
                        double dx = p.x(k) - x, dy = p.y(k) - y;
                        if (dx * dx + dy * dy < s2) {
                            free = false;
                            break;
                        }
                    }
                }
            }
            if (free) {
                int c = cy * nx + cx;
                next[i] = head[c];
                head[c] = i;
                kept.add(i);
            }
        }
        return kept.toArray();
    }
}
