package org.rigidparts.generate;

import java.util.Random;

/** Draws a {@link CaseSpec} on the smallest canvas that holds both poses with a margin. */
public final class CaseGenerator {
    static final int MARGIN = 24;
    private static final int SCRATCH = 2400;

    private CaseGenerator() {
    }

    public static GeneratedCase generate(CaseSpec spec) {
        // Draw on a large scratch canvas with the root at its centre to find the extent.
        double off = Math.max(Math.max(Math.abs(spec.pose1.rootX), Math.abs(spec.pose1.rootY)),
                Math.max(Math.abs(spec.pose2.rootX), Math.abs(spec.pose2.rootY)));
        int side = Math.max(SCRATCH, 2 * (int) Math.ceil(RandomModels.reach(spec.model) + off) + 8);
        HullRenderer scratch = new HullRenderer(side, side);
        Pose s1 = shifted(spec.pose1, side / 2.0, side / 2.0);
        Pose s2 = shifted(spec.pose2, side / 2.0, side / 2.0);
        int[] box = union(bounds(scratch.paint(spec.model, s1), side), bounds(scratch.paint(spec.model, s2), side));
        double dx = MARGIN - box[0] + side / 2.0, dy = MARGIN - box[1] + side / 2.0;
        int width = box[2] - box[0] + 1 + 2 * MARGIN;
        int height = box[3] - box[1] + 1 + 2 * MARGIN;
        HullRenderer renderer = new HullRenderer(width, height);
        Random rng = new Random(spec.seed);
        Pose placed1 = shifted(spec.pose1, dx, dy), placed2 = shifted(spec.pose2, dx, dy);
        RenderedPose p1 = renderer.render(spec.model, placed1, spec.sampling, spec.specks, rng);
        RenderedPose p2 = renderer.render(spec.model, placed2, spec.sampling, spec.specks, rng);
        p1 = spec.style.apply(p1, rng);
        p2 = spec.style.apply(p2, rng);
        return new GeneratedCase(spec, p1, p2, placed1, placed2);
    }

    private static Pose shifted(Pose p, double dx, double dy) {
        return new Pose(p.rootX + dx, p.rootY + dy, p.rootDegrees, p.jointDegrees);
    }

    private static int[] bounds(int[] owner, int side) {
        int[] box = paintedBox(owner, side);
        if (box == null || box[0] == 0 || box[1] == 0 || box[2] == side - 1 || box[3] == side - 1) {
            throw new IllegalStateException("model does not fit the scratch canvas");
        }
        return box;
    }

    /** The box {minX, minY, maxX, maxY} of the painted pixels of a square canvas, or null when none is. */
    static int[] paintedBox(int[] owner, int side) {
        int minX = Integer.MAX_VALUE, minY = Integer.MAX_VALUE, maxX = -1, maxY = -1;
        for (int y = 0; y < side; y++) {
            for (int x = 0; x < side; x++) {
                if (owner[y * side + x] != 0) {
                    minX = Math.min(minX, x);
                    maxX = Math.max(maxX, x);
                    minY = Math.min(minY, y);
                    maxY = Math.max(maxY, y);
                }
            }
        }
        return maxX < 0 ? null : new int[] {minX, minY, maxX, maxY};
    }

    private static int[] union(int[] a, int[] b) {
        return new int[] {Math.min(a[0], b[0]), Math.min(a[1], b[1]), Math.max(a[2], b[2]), Math.max(a[3], b[3])};
    }
}
