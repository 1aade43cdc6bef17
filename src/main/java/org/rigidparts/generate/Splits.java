package org.rigidparts.generate;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Random;

/**
 * The benchmark that measures generalization (issue 39): random articulated
 * objects of every family (ObjectFamilies), in three tiers, sampled dense,
 * traced or sparse, in three splits drawn from seeds apart. Constants are
 * chosen on {@code tune}, a change is checked on {@code test}, and
 * {@code final} is only read to report, once the constants are fixed.
 * Nothing here is committed: {@code generate --benchmark SPLIT} remakes it.
 */
public final class Splits {
    /** The three splits, each from seeds of its own. */
    public enum Split {
        TUNE(1_000_000L), TEST(2_000_000L), FINAL(3_000_000L);

        final long base;

        Split(long base) {
            this.base = base;
        }

        public String label() {
            return name().toLowerCase(Locale.ROOT);
        }

        public static Split parse(String s) {
            for (Split v : values()) {
                if (v.label().equals(s.toLowerCase(Locale.ROOT))) {
                    return v;
                }
            }
            throw new IllegalArgumentException("no split \"" + s + "\"; use tune, test or final");
        }
    }

    /** How hard a pose pair is. */
    public enum Tier {
        /** Moving joints change by 10-30 degrees; a turn of up to 10 degrees; a small shift. */
        EASY(30, 10, 0.05, 0),
        /** 10-60 degrees; a turn of up to 45; a shift of a fifth of the object. */
        MEDIUM(60, 45, 0.2, 0),
        /** 10-120 degrees; any turn; a shift of up to 40 %; noise specks. */
        HARD(120, 180, 0.4, 4);

        final double maxJointChange;
        final double maxTurn;
        final double maxShift;
        final int specks;

        Tier(double maxJointChange, double maxTurn, double maxShift, int specks) {
            this.maxJointChange = maxJointChange;
            this.maxTurn = maxTurn;
            this.maxShift = maxShift;
            this.specks = specks;
        }

        public String label() {
            return name().toLowerCase(Locale.ROOT);
        }
    }


    /** Pairs per split by default: 13 of each family and tier, the kinds in turn. */
    public static final int DEFAULT_PAIRS = 13 * 8 * 3;
    /** The smallest change of a moving joint, degrees; a still joint does not change at all. */
    static final double MIN_JOINT_CHANGE = 10;
    /** Share of joints that keep their angle: then two parts are one to two poses. */
    static final double STILL_SHARE = 0.1;
    /**
     * Pose and size are drawn again while some true part moves less than this,
     * px, from another part's motion ({@link PosePairs#leastRelativeMotion}).
     * A hull pixel lies up to half a diagonal (0.71 px) from the true outline
     * in each pose, so two poses' rounding alone moves a point up to 1.41 px:
     * a part that moves less from its neighbour's motion is one body with it
     * to anything that reads the pixels.
     */
    static final double MIN_RELATIVE_MOTION = 2;
    /** A pose is drawn again while a true part shows less than this share of the hull it shows at rest. */
    static final double MIN_VISIBLE = 0.4;
    static final int TRIES = 200;
    /** Object sizes, the longer side at rest, px: log-uniform between these. */
    static final double MIN_SIZE = 100;
    static final double MAX_SIZE = 2000;

    private Splits() {
    }

    public static List<CaseSpec> cases(Split split, int pairs) {
        List<CaseSpec> out = new ArrayList<>();
        for (int i = 0; i < pairs; i++) {
            out.add(spec(split, i));
        }
        return out;
    }

    /**
     * The filled twins of a split's dense pairs among its first {@code pairs}:
     * the same objects in the same poses, drawn as filled silhouettes with
     * holes (Sampling.FILLED) and named "-filled" for "-dense".
     */
    public static List<CaseSpec> filledCases(Split split, int pairs) {
        List<CaseSpec> out = new ArrayList<>();
        for (int i = 0; i < pairs; i++) {
            CaseSpec dense = spec(split, i);
            if (dense.sampling == Sampling.DENSE) {
                out.add(spec(split, i, true));
            }
        }
        return out;
    }

    /** Pair {@code index} of a split: family, tier and kind take turns, all else is drawn from its seed. */
    public static CaseSpec spec(Split split, int index) {
        return spec(split, index, false);
    }

    private static CaseSpec spec(Split split, int index, boolean filledTwin) {
        ObjectFamilies.Family[] families = ObjectFamilies.Family.values();
        ObjectFamilies.Family family = families[index % families.length];
        Tier tier = Tier.values()[(index / families.length) % Tier.values().length];
        Sampling drawnAs = Sampling.HULLS[(index / (families.length * Tier.values().length))
                % Sampling.HULLS.length];
        Sampling sampling = filledTwin ? Sampling.FILLED : drawnAs;
        long seed = split.base + index;
        Random rng = new Random(seed);
        ArticulatedModel unit = ObjectFamilies.draw(family, rng);
        boolean[] still = new boolean[unit.partCount()];
        double extent = PosePairs.restExtent(unit);
        double[] size = new double[1];
        Pose[] pair = drawApart(unit, extent, tier, rng, still, size);
        double scale = size[0] / extent;
        ArticulatedModel model = unit.scaled(scale);
        Pose p1 = scaled(pair[0], scale), p2 = scaled(pair[1], scale);
        // the twin draws its dense style too, so that the rest of the seed's numbers stay the same
        SamplingStyle drawnStyle = SamplingStyle.draw(rng, drawnAs);
        SamplingStyle style = filledTwin ? SamplingStyle.PLAIN : drawnStyle;
        int[] labels = trueLabels(model, still);
        int stillCount = 0;
        for (boolean s : still) {
            stillCount += s ? 1 : 0;
        }
        String name = String.format(Locale.ROOT, "%s-%03d-%s-%s-%s", split.label(), index, family.label(), tier.label(),
                sampling.name().toLowerCase(Locale.ROOT)) + (style.isPlain() ? "" : "-" + style.label());
        String what = String.format(Locale.ROOT, "%s (%s, %d parts, %d of them one with their parent), %s, %.0f px, "
                + "%s, %s", family.label(), model.name(), model.partCount(), stillCount, tier.label(), size[0],
                sampling.name().toLowerCase(Locale.ROOT), style.label());
        return new CaseSpec(name, what, model, p1, p2, sampling, tier.specks, seed, style, labels);
    }

    /**
     * A pose pair and, in {@code size[0]}, the object's size in px, drawn
     * again while two true parts move less than {@link #MIN_RELATIVE_MOTION}
     * apart at that size ({@code extent}: the unit model's at rest, {@link
     * PosePairs#restExtent}); after {@link #TRIES} draws the last is kept.
     */
    static Pose[] drawApart(ArticulatedModel unit, double extent, Tier tier, Random rng, boolean[] still,
            double[] size) {
        Pose[] pair;
        int tries = 0;
        do {
            pair = PosePairs.draw(unit, tier, rng, still);
            size[0] = MIN_SIZE * Math.pow(MAX_SIZE / MIN_SIZE, rng.nextDouble());
        } while (PosePairs.leastRelativeMotion(unit, pair, trueLabels(unit, still)) * size[0] / extent
                < MIN_RELATIVE_MOTION && ++tries < TRIES);
        return pair;
    }

    private static Pose scaled(Pose p, double s) {
        return new Pose(p.rootX * s, p.rootY * s, p.rootDegrees, p.jointDegrees);
    }

    /**
     * The true label of each part: a part whose joint did not move is one
     * rigid body with its parent, so it takes the parent's label; labels are
     * numbered 1.. in part order.
     */
    static int[] trueLabels(ArticulatedModel model, boolean[] still) {
        int n = model.partCount();
        int[] label = new int[n];
        int next = 0;
        for (int i = 0; i < n; i++) {
            int parent = model.parts().get(i).parent();
            label[i] = parent >= 0 && still[i] ? label[parent] : ++next;
        }
        return label;
    }
}
