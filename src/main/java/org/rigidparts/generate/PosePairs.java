package org.rigidparts.generate;

import java.util.Random;
import org.rigidparts.core.RigidTransform;

/**
 * Pose pairs of a model for the split benchmark: every moving joint turns
 * by 10 degrees up to the tier's most, some joints keep their angle, the
 * whole turns and shifts as the tier allows, and a pair is drawn again while
 * some true part shows too little of its hull (overlap may hide some).
 * {@link #leastRelativeMotion} tells whether two true parts moved apart at all.
 */
final class PosePairs {
    private PosePairs() {
    }

    /**
     * Poses with the root at the origin, in the model's own units; marks in
     * {@code still} the parts whose joint keeps its angle. After {@link
     * Splits#TRIES} draws the last one is kept, however hidden.
     */
    static Pose[] draw(ArticulatedModel model, Splits.Tier tier, Random rng, boolean[] still) {
        int n = model.partCount();
        for (int i = 1; i < n; i++) {
            still[i] = rng.nextDouble() < Splits.STILL_SHARE;
        }
        int[] labels = Splits.trueLabels(model, still);
        int side = canvasSide(model), c = side / 2;
        HullRenderer renderer = new HullRenderer(side, side);
        int[] rest = hull(renderer.paint(model, new Pose(c, c, 0)), side, labels);
        double extent = restExtent(model);
        Pose[] pair = null;
        for (int attempt = 0; attempt < Splits.TRIES; attempt++) {
            pair = drawOnce(model, tier, rng, still, extent);
            if (visible(renderer, model, pair[0], side, labels, rest)
                    && visible(renderer, model, pair[1], side, labels, rest)) {
                break;
            }
        }
        return pair;
    }

    private static Pose[] drawOnce(ArticulatedModel model, Splits.Tier tier, Random rng, boolean[] still,
            double extent) {
        int n = model.partCount();
        double[] j1 = new double[n], j2 = new double[n];
        double spread = tier == Splits.Tier.HARD ? 70 : 40;
        for (int i = 1; i < n; i++) {
            ArticulatedModel.PartSpec p = model.parts().get(i);
            double lo = Math.max(p.minDegrees, -spread), hi = Math.min(p.maxDegrees, spread);
            j1[i] = lo + rng.nextDouble() * (hi - lo);
            if (still[i]) {
                j2[i] = j1[i];
                continue;
            }
            double change = Splits.MIN_JOINT_CHANGE
                    + rng.nextDouble() * (tier.maxJointChange - Splits.MIN_JOINT_CHANGE);
            double sign = rng.nextBoolean() ? 1 : -1;
            if (j1[i] + sign * change > p.maxDegrees || j1[i] + sign * change < p.minDegrees) {
                sign = -sign;
            }
            j2[i] = Math.max(p.minDegrees, Math.min(p.maxDegrees, j1[i] + sign * change));
        }
        double a1 = 360 * rng.nextDouble();
        double a2 = a1 + (2 * rng.nextDouble() - 1) * tier.maxTurn;
        double sx = (2 * rng.nextDouble() - 1) * tier.maxShift * extent;
        double sy = (2 * rng.nextDouble() - 1) * tier.maxShift * extent;
        return new Pose[] {new Pose(0, 0, a1, j1), new Pose(sx, sy, a2, j2)};
    }

    /** Whether every true part shows enough of its hull, the root at the middle of the renderer's canvas. */
    private static boolean visible(HullRenderer renderer, ArticulatedModel model, Pose pose, int side, int[] labels,
            int[] rest) {
        Pose centred = new Pose(side / 2, side / 2, pose.rootDegrees, pose.jointDegrees);
        int[] seen = hull(renderer.paint(model, centred), side, labels);
        for (int l = 1; l < seen.length; l++) {
            if (rest[l] > 0 && seen[l] < Splits.MIN_VISIBLE * rest[l]) {
                return false;
            }
        }
        return true;
    }

    /**
     * How far apart the true parts moved, in the model's units: for each true
     * label the mean, over its pose-1 hull pixels, of the distance between
     * where its own motion and another label's motion take them, least over
     * the other labels; the least over all labels (infinity for one label).
     * Two legs on one hinge that turn by nearly the same angle score near 0:
     * to two poses they are one rigid body, whatever the model says.
     */
    static double leastRelativeMotion(ArticulatedModel model, Pose[] pair, int[] labels) {
        int side = canvasSide(model), c = side / 2;
        Pose centred = new Pose(c, c, pair[0].rootDegrees, pair[0].jointDegrees);
        RigidTransform[] motion = centred.motionsTo(pair[1], model, i -> labels[i]);
        int count = motion.length - 1;
        if (count < 2) {
            return Double.POSITIVE_INFINITY;
        }
        int[] owner = new HullRenderer(side, side).paint(model, centred);
        double[][] apart = new double[count + 1][count + 1];
        int[] points = new int[count + 1];
        for (int y = 1; y < side - 1; y++) {
            for (int x = 1; x < side - 1; x++) {
                int i = y * side + x;
                if (!onHull(owner, i, side)) {
                    continue;
                }
                int k = labels[owner[i] - 1];
                points[k]++;
                double mx = motion[k].applyX(x, y), my = motion[k].applyY(x, y);
                for (int j = 1; j <= count; j++) {
                    apart[k][j] += Math.hypot(motion[j].applyX(x, y) - mx, motion[j].applyY(x, y) - my);
                }
            }
        }
        double least = Double.POSITIVE_INFINITY;
        for (int k = 1; k <= count; k++) {
            for (int j = 1; j <= count && points[k] > 0; j++) {
                if (j != k) {
                    least = Math.min(least, apart[k][j] / points[k]);
                }
            }
        }
        return least;
    }

    /** Hull pixels per true label (index = label). */
    private static int[] hull(int[] owner, int side, int[] labels) {
        int max = 0;
        for (int l : labels) {
            max = Math.max(max, l);
        }
        int[] count = new int[max + 1];
        for (int y = 1; y < side - 1; y++) {
            for (int x = 1; x < side - 1; x++) {
                int i = y * side + x;
                if (onHull(owner, i, side)) {
                    count[labels[owner[i] - 1]]++;
                }
            }
        }
        return count;
    }

    /** Whether pixel i (not on the canvas's border) is painted and has an unpainted 4-neighbour. */
    private static boolean onHull(int[] owner, int i, int side) {
        return owner[i] != 0 && (owner[i - 1] == 0 || owner[i + 1] == 0 || owner[i - side] == 0
                || owner[i + side] == 0);
    }

    /** The side of a square canvas that holds the model in any pose with its root at the centre. */
    private static int canvasSide(ArticulatedModel model) {
        return 2 * (int) Math.ceil(RandomModels.reach(model)) + 8;
    }

    /** The longer side of the model's bounding box at rest, in its own units. */
    static double restExtent(ArticulatedModel model) {
        int side = canvasSide(model), c = side / 2;
        int[] owner = new HullRenderer(side, side).paint(model, new Pose(c, c, 0));
        int[] box = CaseGenerator.paintedBox(owner, side);
        return box == null ? 1 : Math.max(box[2] - box[0], box[3] - box[1]) + 1;
    }
}
