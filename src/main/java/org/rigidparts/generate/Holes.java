package org.rigidparts.generate;

import org.rigidparts.core.DistanceTransform;

/**
 * Holes for filled silhouettes: every other part (the 2nd, 4th, ...) that is
 * at least {@link #MIN_DEPTH} px deep gets a round hole at its deepest
 * point, a third as wide as that depth, so that two thirds of the material
 * stays around it. Found in the part's own frame, the hole moves with it.
 */
final class Holes {
    /** Parts thinner than twice this, px, get no hole. */
    static final double MIN_DEPTH = 9;

    private Holes() {
    }

    /** Per part (0-based) its hole in part coordinates, {cx, cy, r}, or null. */
    static double[][] of(ArticulatedModel model) {
        double[][] out = new double[model.partCount()][];
        for (int i = 1; i < model.partCount(); i += 2) {
            ArticulatedModel.PartSpec p = model.parts().get(i);
            double reach = 0;
            for (PartShape s : p.shapes) {
                reach = Math.max(reach, s.reach());
            }
            int half = (int) Math.ceil(reach) + 1, side = 2 * half + 1;
            int[] owner = new int[side * side];
            double[] frame = {1, 0, half, half, 0};
            for (PartShape s : p.shapes) {
                s.paint(owner, side, side, 1, frame);
            }
            boolean[] inside = new boolean[owner.length];
            for (int k = 0; k < owner.length; k++) {
                inside[k] = owner[k] != 0;
            }
            int[] depth = DistanceTransform.squared(inside, false, side, side, true);
            int deepest = 0;
            for (int k = 1; k < depth.length; k++) {
                if (depth[k] > depth[deepest]) {
                    deepest = k;
                }
            }
            double d = Math.sqrt(depth[deepest]);
            if (d >= MIN_DEPTH) {
                out[i] = new double[] {deepest % side - half, deepest / side - half, d / 3};
            }
        }
        return out;
    }

    /** Clears each hole's pixels that its own part holds (another part lying over it stays). */
    static void punch(int[] owner, int width, int height, double[][] holes, double[][] frames) {
        int[] mark = new int[owner.length];
        for (int i = 0; i < holes.length; i++) {
            if (holes[i] == null) {
                continue;
            }
            Ellipse.circle(holes[i][0], holes[i][1], holes[i][2]).paint(mark, width, height, i + 1, frames[i]);
        }
        for (int k = 0; k < owner.length; k++) {
            if (mark[k] != 0 && owner[k] == mark[k]) {
                owner[k] = 0;
            }
        }
    }
}
