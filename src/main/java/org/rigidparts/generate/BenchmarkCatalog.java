package org.rigidparts.generate;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Random;

/**
 * The generated benchmark of {@code test-data/bench/}: seven kinds of
 * articulated object, three tiers of difficulty, several random pose pairs
 * per object and tier, each drawn dense and traced. Poses are drawn from a
 * seeded generator, so the same code always gives the same files.
 *
 * <p>Every joint moves by at least {@link #MIN_JOINT_CHANGE} degrees: a joint
 * that keeps its angle joins two parts that move as one, and no method can
 * tell them apart from two poses.
 */
public final class BenchmarkCatalog {
    /** The smallest change of every joint angle between the two poses, degrees. */
    public static final double MIN_JOINT_CHANGE = 10;
    /** A pose is redrawn when a part shows less than this share of the hull it shows at rest. */
    static final double MIN_VISIBLE = 0.5;
    private static final int CANVAS = 1000;
    private static final int TRIES = 400;

    /** How hard a pose pair is. */
    public enum Tier {
        /** Joint changes up to 25 degrees, the same orientation, a small shift. */
        EASY(25, 0, 10, 0, false),
        /** Joint changes up to 50 degrees, a turn of up to 45 degrees, a shift. */
        MEDIUM(50, 45, 60, 0, false),
        /** Joint changes up to 90 degrees, any turn, parts touching, noise specks. */
        HARD(90, 180, 80, 4, true);

        final double maxJointChange;
        final double maxTurn;
        final double maxShift;
        final int specks;
        final boolean contact;

        Tier(double maxJointChange, double maxTurn, double maxShift, int specks, boolean contact) {
            this.maxJointChange = maxJointChange;
            this.maxTurn = maxTurn;
            this.maxShift = maxShift;
            this.specks = specks;
            this.contact = contact;
        }

        public String label() {
            return name().toLowerCase(Locale.ROOT);
        }
    }

    private BenchmarkCatalog() {
    }

    /** The objects of the benchmark with the angle at which each stands upright, and pairs per tier. */
    private static Object[][] objects() {
        return new Object[][] {
            {Models.puppet(), -90.0, 3},
            {Models.chain(2), 0.0, 2},
            {Models.chain(3), 0.0, 2},
            {Models.chain(4), 0.0, 2},
            {Models.star(), 0.0, 2},
            {Models.scissors(), 0.0, 2},
            {Models.animal(), 0.0, 2},
        };
    }

    public static List<CaseSpec> cases() {
        List<CaseSpec> out = new ArrayList<>();
        Object[][] objects = objects();
        for (int o = 0; o < objects.length; o++) {
            ArticulatedModel model = (ArticulatedModel) objects[o][0];
            double upright = (Double) objects[o][1];
            int pairs = (Integer) objects[o][2];
            for (Tier tier : Tier.values()) {
                for (int k = 1; k <= pairs; k++) {
                    long seed = 10000L * (o + 1) + 100L * tier.ordinal() + k;
                    Pose[] pair = posePair(model, upright, tier, new Random(seed));
                    String name = model.name() + "-" + tier.label() + "-" + k;
                    String what = describe(model, tier, pair);
                    out.add(new CaseSpec(name + "-dense", what + "; every hull pixel", model, pair[0], pair[1],
                            Sampling.DENSE, tier.specks, seed));
                    out.add(new CaseSpec(name + "-traced", what + "; points every 7-10 px", model, pair[0], pair[1],
                            Sampling.TRACED, tier.specks, seed + 50));
                }
            }
        }
        return out;
    }

    /** The tier named in a benchmark case's name, or null for another case. */
    public static Tier tierOf(String caseName) {
        for (Tier t : Tier.values()) {
            if (caseName.contains("-" + t.label() + "-")) {
                return t;
            }
        }
        return null;
    }

    /**
     * Draws poses until both show every part well enough and, in the hard
     * tier, parts touch in one of them (where the object allows it: after
     * {@link #TRIES} draws without contact, the last visible pair is kept).
     */
    public static Pose[] posePair(ArticulatedModel model, double upright, Tier tier, Random rng) {
        HullRenderer renderer = new HullRenderer(CANVAS, CANVAS);
        int[] rest = visibleHull(model, renderer.paint(model, new Pose(CANVAS / 2.0, CANVAS / 2.0, upright)));
        Pose[] fallback = null;
        for (int attempt = 0; attempt < TRIES; attempt++) {
            Pose[] pair = draw(model, upright, tier, rng);
            int[] o1 = renderer.paint(model, pair[0]), o2 = renderer.paint(model, pair[1]);
            if (!visible(model, o1, rest) || !visible(model, o2, rest)) {
                continue;
            }
            if (!tier.contact || touching(model, o1, pair[0]) || touching(model, o2, pair[1])) {
                return pair;
            }
            fallback = pair;
        }
        if (fallback == null) {
            throw new IllegalStateException("no visible pose pair for " + model.name());
        }
        return fallback;
    }

    private static Pose[] draw(ArticulatedModel model, double upright, Tier tier, Random rng) {
        int n = model.partCount();
        double[] j1 = new double[n], j2 = new double[n];
        double spread = tier == Tier.HARD ? 60 : 30;
        for (int i = 1; i < n; i++) {
            ArticulatedModel.PartSpec p = model.parts().get(i);
            double lo = Math.max(p.minDegrees, -spread), hi = Math.min(p.maxDegrees, spread);
            j1[i] = lo + rng.nextDouble() * (hi - lo);
            double change = MIN_JOINT_CHANGE + rng.nextDouble() * (tier.maxJointChange - MIN_JOINT_CHANGE);
            double sign = rng.nextBoolean() ? 1 : -1;
            if (j1[i] + sign * change > p.maxDegrees || j1[i] + sign * change < p.minDegrees) {
                sign = -sign;
            }
            double room = sign > 0 ? p.maxDegrees - j1[i] : j1[i] - p.minDegrees;
            j2[i] = j1[i] + sign * Math.max(MIN_JOINT_CHANGE, Math.min(change, room));
        }
        double c = CANVAS / 2.0;
        double a1 = upright + (tier == Tier.EASY ? 0 : rng.nextDouble() * 20 - 10);
        double a2 = a1 + (rng.nextDouble() * 2 - 1) * tier.maxTurn;
        double sx = (rng.nextDouble() * 2 - 1) * tier.maxShift, sy = (rng.nextDouble() * 2 - 1) * tier.maxShift;
        return new Pose[] {new Pose(c, c, a1, j1), new Pose(c + sx, c + sy, a2, j2)};
    }

    /** Hull pixels per part (index = label). */
    private static int[] visibleHull(ArticulatedModel model, int[] owner) {
        int[] count = new int[model.partCount() + 1];
        for (int y = 1; y < CANVAS - 1; y++) {
            for (int x = 1; x < CANVAS - 1; x++) {
                int i = y * CANVAS + x, l = owner[i];
                if (l != 0 && (owner[i - 1] == 0 || owner[i + 1] == 0 || owner[i - CANVAS] == 0
                        || owner[i + CANVAS] == 0)) {
                    count[l]++;
                }
            }
        }
        return count;
    }

    private static boolean visible(ArticulatedModel model, int[] owner, int[] rest) {
        int[] count = visibleHull(model, owner);
        for (int l = 1; l < count.length; l++) {
            if (count[l] < MIN_VISIBLE * rest[l]) {
                return false;
            }
        }
        return true;
    }

    /**
     * Whether two parts touch away from a joint they share: neighbouring
     * pixels of parts that are not parent and child, or of parent and child
     * farther than three disc radii from their joint.
     */
    static boolean touching(ArticulatedModel model, int[] owner, Pose pose) {
        double[][] f = pose.partFrames(model);
        for (int y = 1; y < CANVAS - 1; y++) {
            for (int x = 1; x < CANVAS - 1; x++) {
                int a = owner[y * CANVAS + x];
                if (a == 0) {
                    continue;
                }
                int[] nbs = {owner[y * CANVAS + x + 1], owner[(y + 1) * CANVAS + x]};
                for (int b : nbs) {
                    if (b != 0 && b != a && awayFromJoint(model, f, a - 1, b - 1, x, y)) {
                        return true;
                    }
                }
            }
        }
        return false;
    }

    private static boolean awayFromJoint(ArticulatedModel model, double[][] f, int a, int b, int x, int y) {
        int child = model.parts().get(a).parent == b ? a : model.parts().get(b).parent == a ? b : -1;
        if (child < 0) {
            return true;
        }
        double reach = 3 * model.parts().get(child).discRadius;
        return Math.hypot(x - f[child][2], y - f[child][3]) > reach;
    }

    private static String describe(ArticulatedModel model, Tier tier, Pose[] pair) {
        double maxChange = 0;
        for (int i = 1; i < model.partCount(); i++) {
            maxChange = Math.max(maxChange, Math.abs(pair[1].jointDegrees(i) - pair[0].jointDegrees(i)));
        }
        return String.format(Locale.ROOT, "%s, %s: joints change %.0f-%.0f degrees (largest %.0f), turned %.0f",
                model.name(), tier.label(), MIN_JOINT_CHANGE, tier.maxJointChange, maxChange,
                pair[1].rootDegrees - pair[0].rootDegrees);
    }
}
