package org.rigidparts.refine;

import java.util.Arrays;
import org.rigidparts.core.CurveDistance;
import org.rigidparts.core.GridIndex;
import org.rigidparts.core.IntList;
import org.rigidparts.core.MemoKey;
import org.rigidparts.core.Neighbourhoods;
import org.rigidparts.core.OppositePoints;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Procrustes;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.Select;
import org.rigidparts.core.Silhouette;

/**
 * Refines a segmentation as a whole once its parts have been found: every
 * point goes to the part whose motion explains it best, smoothed over its
 * hull neighbours; each part's motion is refitted to its points against the
 * other pose's curve; parts whose motions explain each other's points are
 * merged, and parts too small to be real are dissolved. This repeats until
 * the labels settle.
 *
 * <p>A point's cost for a part is its point-to-curve residual under the
 * part's motion, squared and truncated at tau and scaled to [0, 1], measured
 * against the other pose's points of that part, so that the two poses'
 * labels agree: a point no motion explains costs 1 whichever part it joins.
 * The labelling minimises the sum of these costs plus {@code smoothing}
 * times the share of a point's neighbours with another label (iterated
 * conditional modes). Two parts that move alike are fitted together and
 * merged when that raises the total cost by less than {@code mergeCost}, the
 * price of keeping a part, or by only a little per point (see rises).
 */
public final class GlobalRefinement {
    /** Rounds of labelling, refitting and merging at most. */
    static final int MAX_ROUNDS = 8;
    /** Sweeps of iterated conditional modes per round at most. */
    static final int MAX_SWEEPS = 10;
    /** Alignment steps per part and round. */
    static final int FIT_STEPS = 4;
    /** Neighbours a point's smoothing term looks at, at most. */
    static final int MAX_NEIGHBOURS = 8;

    /**
     * What the energy charges for a point that no curve explains but that
     * its own part's motion carries inside the other pose's silhouette:
     * there it is most likely hidden, where contact fused the hull with
     * another part's, rather than wrong. The labelling still charges it a
     * whole point, unless made {@link #withChargedLabels}. On the benchmark (docs/benchmarks.md) charges from 0.6 to
     * 0.9 put the same number of pairs right; 0.9 is the one that lost none
     * that were right without it. This is the default; the feature
     * pipeline runs a second search at a lower charge (see
     * {@link #withHiddenCharge}).
     */
    static final double HIDDEN = 0.9;

    private final double hiddenCharge;
    /** Whether the labelling, too, charges a hidden point the hidden charge instead of a whole point. */
    private final boolean chargedLabels;
    /**
     * Every refinement made so far by its start (labels and motions), shared
     * with the copies at other hidden charges: the charge changes no
     * labelling, and the second search meets most of the first one's starts.
     * A charged labelling's starts carry their charge, so they stay apart.
     */
    private final java.util.concurrent.ConcurrentHashMap<MemoKey, Result> made;
    /**
     * The curves of parts' points made so far, by pose and members: the cost
     * matrices of every round and of every refinement of the pair ask for the
     * curves of the same parts again and again. Emptied once the curves in it
     * hold {@link #CURVE_POINTS_KEPT} times the pair's points (about 80 bytes
     * a point), so that its memory stays bounded.
     */
    private final java.util.concurrent.ConcurrentHashMap<MemoKey, CurveDistance> partCurves;
    private final java.util.concurrent.atomic.AtomicLong partCurvePoints;
    static final int CURVE_POINTS_KEPT = 32;
    /**
     * The cost columns made so far (see {@link #column}), by pose, motion,
     * curve and labelling, shared with the copies at other hidden charges:
     * the searches refine many starts that share parts, and a part whose
     * labels and start are the same again ends at the same motion, so about
     * a fifth of all columns are ones made before. Emptied once it holds
     * {@link #COLUMN_VALUES_KEPT} numbers (16 MB).
     */
    private final java.util.concurrent.ConcurrentHashMap<ColumnKey, double[]> columns;
    private final java.util.concurrent.atomic.AtomicLong columnValues;
    static final int COLUMN_VALUES_KEPT = 1 << 21;
    /**
     * The fits of {@link #refit(int[], int[], RigidTransform)} made so far,
     * by both poses' members and the start to the bit, shared with the
     * copies at other hidden charges (a fit does not depend on the charge):
     * the refinements of pruning and fusion try the same merges from the
     * same motions again, a quarter of the fitted points on
     * ArticulatedBody3. Emptied once its keys hold {@link #FIT_POINTS_KEPT}
     * members (4 MB).
     */
    private final java.util.concurrent.ConcurrentHashMap<MemoKey, RigidTransform> fits;
    private final java.util.concurrent.atomic.AtomicLong fitPoints;
    static final int FIT_POINTS_KEPT = 1 << 20;
    private final PointSet[] poses;
    private final CurveDistance[] curves;
    private final Silhouette[] silhouettes;

    private final int[][][] neighbours;
    /** Per pose, each point's opposite hull point across the inside (OppositePoints), or -1. */
    private final int[][] opposite;
    /** Typical thickness of the object's limbs: the median length of the opposite points' chords, px, or 0. */
    /**
     * Per pose and point, the points whose labelling reads its label: those
     * that list it as a neighbour or as their opposite point.
     */
    private final int[][][] dependents;
    private final double thickness;
    private final double tau;
    private final double smoothing;
    private final double mergeCost;
    private final int[] minPart;
    private final double reach;
    private final double linkRadius;

    /**
     * @param tau residual at which a point counts as unexplained, px
     * @param neighbourRadius hull neighbourhood of the smoothing term, px
     * @param reach largest gap a curve segment bridges, px
     * @param smoothing weight of the smoothing term against a point's cost
     * @param mergeCost rise in total cost below which two parts merge
     * @param minPart1 fewest pose-1 points of a part
     * @param minPart2 fewest pose-2 points of a part
     * @param linkRadius pieces of a part farther apart than this in pose 1 are
     *        split, and parts this far apart are never merged, px
     */
    public GlobalRefinement(PointSet pose1, PointSet pose2, double tau, double neighbourRadius, double reach,
            double smoothing, double mergeCost, int minPart1, int minPart2, double linkRadius) {
        this(new CurveDistance(pose1, reach), new CurveDistance(pose2, reach), tau, neighbourRadius, smoothing,
                mergeCost, minPart1, minPart2, linkRadius);
    }

    /**
     * As above, on the curves of both poses made already (the pipeline
     * measures the hulls' roughness on them for tau); the reach is theirs.
     */
    public GlobalRefinement(CurveDistance curve1, CurveDistance curve2, double tau, double neighbourRadius,
            double smoothing, double mergeCost, int minPart1, int minPart2, double linkRadius) {
        if (curve1.reach() != curve2.reach()) {
            throw new IllegalArgumentException("both curves need the same reach");
        }
        PointSet pose1 = curve1.points(), pose2 = curve2.points();
        double reach = curve1.reach();
        this.linkRadius = linkRadius;
        this.poses = new PointSet[] {pose1, pose2};
        this.reach = reach;
        this.curves = new CurveDistance[] {curve1, curve2};
        // discs of half the reach close every gap a curve segment bridges
        this.silhouettes = new Silhouette[] {pose1.silhouette(reach / 2), pose2.silhouette(reach / 2)};
        this.neighbours = new int[][][] {neighbourLists(pose1, neighbourRadius), neighbourLists(pose2, neighbourRadius)};
        this.opposite = new int[2][];
        for (int pose = 0; pose < 2; pose++) {
            opposite[pose] = linkRadius > 0 && OPPOSITE_WEIGHT > 0
                    ? OppositePoints.find(poses[pose], silhouettes[pose], 1.5 * reach, linkRadius)
                    : null;
        }
        this.dependents = new int[][][] {dependents(neighbours[0], opposite[0]),
            dependents(neighbours[1], opposite[1])};
        this.thickness = UnlinkedSets.medianChord(poses, opposite);
        this.tau = tau;
        this.smoothing = smoothing;
        this.mergeCost = mergeCost;
        this.minPart = new int[] {minPart1, minPart2};
        this.hiddenCharge = HIDDEN;
        this.chargedLabels = false;
        this.made = new java.util.concurrent.ConcurrentHashMap<>();
        this.partCurves = new java.util.concurrent.ConcurrentHashMap<>();
        this.columns = new java.util.concurrent.ConcurrentHashMap<>();
        this.columnValues = new java.util.concurrent.atomic.AtomicLong();
        this.partCurvePoints = new java.util.concurrent.atomic.AtomicLong();
        this.fits = new java.util.concurrent.ConcurrentHashMap<>();
        this.fitPoints = new java.util.concurrent.atomic.AtomicLong();
    }

    private GlobalRefinement(GlobalRefinement g, double hiddenCharge, boolean chargedLabels) {
        this.hiddenCharge = hiddenCharge;
        this.chargedLabels = chargedLabels;
        this.made = g.made;
        this.partCurves = g.partCurves;
        this.partCurvePoints = g.partCurvePoints;
        this.fits = g.fits;
        this.fitPoints = g.fitPoints;
        this.columns = g.columns;
        this.columnValues = g.columnValues;
        this.poses = g.poses;
        this.curves = g.curves;
        this.silhouettes = g.silhouettes;
        this.neighbours = g.neighbours;
        this.opposite = g.opposite;
        this.dependents = g.dependents;
        this.thickness = g.thickness;
        this.tau = g.tau;
        this.smoothing = g.smoothing;
        this.mergeCost = g.mergeCost;
        this.minPart = g.minPart;
        this.reach = g.reach;
        this.linkRadius = g.linkRadius;
    }

    /**
     * The same refinement (it shares every structure with this one) whose
     * energy charges {@code charge} of a point for a hidden point instead.
     */
    public GlobalRefinement withHiddenCharge(double charge) {
        return new GlobalRefinement(this, charge, chargedLabels);
    }

    /** The same refinement whose labelling charges hidden points as its energy does. */
    public GlobalRefinement withChargedLabels() {
        return new GlobalRefinement(this, hiddenCharge, true);
    }

    /** The residual at which a point counts as unexplained, px. */
    public double tau() {
        return tau;
    }

    /** What the energy charges for a hidden point, in points. */
    public double hiddenCharge() {
        return hiddenCharge;
    }

    /** What the refinement ends with. Labels are 1..parts; motions and residuals are indexed by label. */
    public static final class Result {
        public final int[] labels1;
        public final int[] labels2;
        public final RigidTransform[] motions;
        /** Root-mean-square point-to-curve residual of each part's points, both poses, truncated at tau. */
        public final double[] residuals;
        /** Share of all points whose residual under their own part is below tau. */
        public final double explained;
        /** For each label given to {@link #refine}, the label it ended in, 0 when dissolved. */
        public final int[] mapping;
        /**
         * What the segmentation costs: every point's cost under its own part,
         * (the hidden charge for a point its motion carries inside the other pose's
         * silhouette), the share BOUNDARY_WEIGHT of the smoothing term, and
         * the merge cost for every part. Lower is better; it compares
         * segmentations of the same pair.
         */
        public final double energy;
        /**
         * Sets of parts, beyond one, that no joint links (see unlinkedSets): 0
         * for an articulated object whose parts all hang together.
         */
        public final int unlinked;
        /** Points that no curve explains but that their part's motion carries inside the other silhouette. */
        public final int hidden;
        /** What the energy charged for each of them. */
        private final double hiddenCharge;

        Result(int[] labels1, int[] labels2, RigidTransform[] motions, double[] residuals, double explained,
                int[] mapping, double energy, int unlinked, int hidden, double hiddenCharge) {
            this.hidden = hidden;
            this.hiddenCharge = hiddenCharge;
            this.energy = energy;
            this.unlinked = unlinked;
            this.labels1 = labels1;
            this.labels2 = labels2;
            this.motions = motions;
            this.residuals = residuals;
            this.explained = explained;
            this.mapping = mapping;
        }

        public int partCount() {
            return motions.length - 1;
        }

        /** The energy had each hidden point been charged {@code charge} of a point. */
        public double energyAt(double charge) {
            return energy + (charge - hiddenCharge) * hidden;
        }

        /** The same result with its energy at another hidden charge. */
        Result chargedAt(double charge) {
            return new Result(labels1, labels2, motions, residuals, explained, mapping, energyAt(charge), unlinked,
                    hidden, charge);
        }
    }

    /**
     * @param labels1 initial pose-1 labels, 1..motions.length-1, 0 for unassigned
     * @param labels2 initial pose-2 labels
     * @param motions initial motion of each label, index 0 unused
     */
    public Result refine(int[] labels1, int[] labels2, RigidTransform[] motions) {
        MemoKey start = start(labels1, labels2, motions, chargedLabels ? hiddenCharge : Double.NaN);
        Result known = made.get(start);
        if (known == null) {
            known = refineFrom(labels1, labels2, motions);
            made.putIfAbsent(start, known);
        }
        return known.hiddenCharge == hiddenCharge ? known : known.chargedAt(hiddenCharge);
    }

    /**
     * What a refinement starts from: the labels, each motion (NaN for a
     * missing one) and the labelling's charge (NaN for whole points). The
     * key copies the arrays, so later changes by the caller do not reach it.
     */
    private static MemoKey start(int[] labels1, int[] labels2, RigidTransform[] motions, double charge) {
        double[] v = new double[3 * motions.length + 1];
        v[3 * motions.length] = charge;
        for (int k = 0; k < motions.length; k++) {
            RigidTransform m = motions[k];
            v[3 * k] = m == null ? Double.NaN : m.angle();
            v[3 * k + 1] = m == null ? Double.NaN : m.tx();
            v[3 * k + 2] = m == null ? Double.NaN : m.ty();
        }
        return new MemoKey(new int[][] {labels1, labels2}, v);
    }

    private Result refineFrom(int[] labels1, int[] labels2, RigidTransform[] motions) {
        int given = motions.length - 1;
        int[][] labels = {labels1.clone(), labels2.clone()};
        if (given == 0) {
            return nothingExplained(labels1.length, labels2.length);
        }
        RigidTransform[] t = linkRadius > 0 ? splitDistantPieces(labels, motions) : motions.clone();
        int parts = t.length - 1;
        boolean[] alive = new boolean[parts + 1];
        int[] mapping = new int[parts + 1];
        for (int k = 1; k <= parts; k++) {
            alive[k] = true;
            mapping[k] = k;
        }
        LastNearest near = new LastNearest(parts);
        // Motions first: the labels given are the better half of what a detection knows.
        for (int k = 1; k <= parts; k++) {
            t[k] = refit(k, labels, t[k]);
        }
        fillUnassigned(labels, t, alive, parts, near);
        double[][] cost = new double[2][];
        for (int round = 0; round < MAX_ROUNDS; round++) {
            boolean changed = false;
            int[] before = labels[1].clone(); // the pose-1 labelling leaves pose 2's labels alone
            for (int pose = 0; pose < 2; pose++) {
                cost[pose] = costs(pose, t, alive, labels[1 - pose], near);
                changed |= label(pose, labels[pose], cost[pose], alive, parts);
            }
            recost(cost[0], t, alive, before, labels[1], near);
            changed |= merge(labels, cost, alive, parts, mapping, t, near);
            changed |= dissolve(labels, alive, parts, mapping);
            if (changed) {
                fillUnassigned(labels, t, alive, parts, near);
            }
            for (int k = 1; k <= parts; k++) {
                if (alive[k]) {
                    t[k] = refit(k, labels, t[k]);
                }
            }
            if (!changed && round > 0) {
                break;
            }
        }
        int[] before = labels[1].clone();
        for (int pose = 0; pose < 2; pose++) {
            cost[pose] = costs(pose, t, alive, labels[1 - pose], near);
            label(pose, labels[pose], cost[pose], alive, parts);
        }
        recost(cost[0], t, alive, before, labels[1], near);
        Result r = compact(labels, cost, t, alive, mapping, parts);
        // report the mapping of the labels given, through the label each one's largest piece kept
        int[] givenMapping = new int[given + 1];
        for (int k = 1; k <= given; k++) {
            givenMapping[k] = r.mapping[k];
        }
        return new Result(r.labels1, r.labels2, r.motions, r.residuals, r.explained, givenMapping, r.energy,
                r.unlinked, r.hidden, hiddenCharge);
    }

    /**
     * The segmentation without parts: every point unassigned and, with no
     * motion to carry it anywhere, unexplained at a whole point, and no
     * boundary or part price to pay. A discovery that found nothing ends
     * here: the labelling needs at least one live part.
     */
    private Result nothingExplained(int n1, int n2) {
        return new Result(new int[n1], new int[n2], new RigidTransform[1], new double[1], 0, new int[1], n1 + n2,
                0, 0, hiddenCharge);
    }

    /**
     * A fusion of two segmentations of the same pair (a fusion move): every
     * point starts with the label of whichever segmentation explains it
     * better, each judged under its own part's motion against that part's
     * points in the other pose (ties go to {@code a}), and the whole is
     * refined. Two searches that each found different parts right then give
     * one segmentation with both; the energy tells whether it is better.
     */
    public Result fuse(Result a, Result b) {
        int na = a.partCount(), nb = b.partCount();
        RigidTransform[] motions = new RigidTransform[na + nb + 1];
        System.arraycopy(a.motions, 1, motions, 1, na);
        System.arraycopy(b.motions, 1, motions, na + 1, nb);
        int[][] labels = new int[2][];
        for (int pose = 0; pose < 2; pose++) {
            int[] la = pose == 0 ? a.labels1 : a.labels2, lb = pose == 0 ? b.labels1 : b.labels2;
            int[] oa = pose == 0 ? a.labels2 : a.labels1, ob = pose == 0 ? b.labels2 : b.labels1;
            double[] ca = ownCosts(pose, la, oa, a.motions), cb = ownCosts(pose, lb, ob, b.motions);
            labels[pose] = new int[la.length];
            for (int i = 0; i < la.length; i++) {
                labels[pose][i] = cb[i] < ca[i] ? lb[i] + na : la[i];
            }
        }
        return refine(labels[0], labels[1], motions);
    }

    /** Each point's cost under its own label's motion, against that label's points in the other pose. */
    private double[] ownCosts(int pose, int[] labels, int[] otherLabels, RigidTransform[] motions) {
        PointSet p = poses[pose];
        double[] c = new double[labels.length];
        java.util.Arrays.fill(c, 1.0);
        for (int k = 1; k < motions.length; k++) {
            CurveDistance target = curveOf(1 - pose, otherLabels, k);
            if (target == null) {
                continue;
            }
            RigidTransform m = pose == 0 ? motions[k] : motions[k].inverse();
            for (int i = 0; i < labels.length; i++) {
                if (labels[i] == k) {
                    c[i] = cost(target, p.x(i), p.y(i), m);
                }
            }
        }
        return c;
    }

    /**
     * A rigid part that came out as pieces far apart in pose 1 is most likely
     * two parts one motion happens to explain (two alike limbs, say): each
     * piece beyond the largest gets its own label with the same motion, to be
     * refitted on its own. Their pose-2 points are left for relabelling.
     */
    private RigidTransform[] splitDistantPieces(int[][] labels, RigidTransform[] motions) {
        java.util.List<RigidTransform> out = new java.util.ArrayList<>(java.util.Arrays.asList(motions));
        int given = motions.length - 1;
        PointSet p = poses[0];
        for (int k = 1; k <= given; k++) {
            int[] members = IntList.indicesOf(labels[0], k);
            if (members.length == 0) {
                continue;
            }
            org.rigidparts.core.RegionGrowing.Components c = org.rigidparts.core.RegionGrowing.ofMembers(p,
                    members, linkRadius);
            if (c.count() < 2) {
                continue;
            }
            int keep = c.largest();
            int[] newLabel = new int[c.count()];
            for (int piece = 0; piece < c.count(); piece++) {
                if (piece != keep) {
                    out.add(motions[k]);
                    newLabel[piece] = out.size() - 1;
                }
            }
            for (int i : members) {
                if (c.componentOf(i) != keep) {
                    labels[0][i] = newLabel[c.componentOf(i)];
                }
            }
            for (int j = 0; j < labels[1].length; j++) {
                if (labels[1][j] == k) {
                    labels[1][j] = 0;
                }
            }
        }
        return out.toArray(new RigidTransform[0]);
    }

    /** Whether some pose-1 point of a lies within the link radius of one of b. */
    private boolean near(int[] labels1, int a, int b) {
        int[] mb = IntList.indicesOf(labels1, b);
        if (mb.length == 0) {
            return false;
        }
        PointSet pb = poses[0].subset(mb);
        GridIndex ib = new GridIndex(pb, Math.max(1.0, linkRadius));
        PointSet p = poses[0];
        for (int i = 0; i < labels1.length; i++) {
            if (labels1[i] == a) {
                if (ib.anyWithin(p.x(i), p.y(i), linkRadius)) {
                    return true;
                }
            }
        }
        return false;
    }

    /**
     * Truncated, scaled squared residual of every point (rows) under every
     * part's motion (columns), measured to the curve of the other pose's
     * points of that part, so that both poses' labels agree; with
     * {@code otherLabels} null, to the whole other pose.
     */
    private double[] costs(int pose, RigidTransform[] t, boolean[] alive, int[] otherLabels, LastNearest near) {
        int parts = t.length - 1, n = poses[pose].size();
        double[] c = new double[n * (parts + 1)];
        for (int k = 1; k <= parts; k++) {
            if (alive[k]) {
                column(pose, t, k, otherLabels, c, near);
            }
        }
        return c;
    }

    /**
     * Brings a pose-1 cost matrix made against pose-2 labels {@code before}
     * up to date with {@code after}, the same motions: only the columns of
     * parts that gained or lost a pose-2 point change, so only those are
     * made again. The pose-2 labelling moves few points once a refinement
     * settles, so most of the matrix stays.
     */
    private void recost(double[] cost0, RigidTransform[] t, boolean[] alive, int[] before, int[] after,
            LastNearest near) {
        boolean[] dirty = new boolean[t.length];
        for (int j = 0; j < after.length; j++) {
            if (before[j] != after[j]) {
                dirty[Math.max(0, before[j])] = true;
                dirty[Math.max(0, after[j])] = true;
            }
        }
        for (int k = 1; k < t.length; k++) {
            if (dirty[k] && alive[k]) {
                column(0, t, k, after, cost0, near);
            }
        }
    }

    /**
     * For one refinement, per pose and part, the curve its cost column was
     * last measured against, the part's own or the whole other pose's, and
     * each point's nearest sample on it then: a round moves a part's motion a
     * little, so the last answer is most often the answer again (see
     * CurveDistance#distanceAtMost with a guess). Only read as a guess: the
     * costs are the same numbers without it.
     */
    private static final class LastNearest {
        private final CurveDistance[][] curve;
        private final int[][][] near;

        LastNearest(int parts) {
            curve = new CurveDistance[4][parts + 1];
            near = new int[4][parts + 1][];
        }

        /** @param whole whether {@code target} is the whole other pose's curve, not part k's */
        int[] of(int pose, int k, CurveDistance target, boolean whole, int n) {
            // the whole pose's curve and a part's alternate: each keeps its own answers
            int slot = 2 * pose + (whole ? 0 : 1);
            if (curve[slot][k] != target) {
                curve[slot][k] = target;
                if (near[slot][k] == null) {
                    near[slot][k] = new int[n];
                }
                java.util.Arrays.fill(near[slot][k], -1);
            }
            return near[slot][k];
        }
    }

    /**
     * What a cost column depends on besides the fixed poses, tau and
     * silhouettes: the pose, the motion (to the bit), the curve measured
     * against (the very object: the curves of parts come from a memo) and
     * whether hidden points are marked.
     */
    private static final class ColumnKey {
        private final int pose;
        private final long angle;
        private final long tx;
        private final long ty;
        private final CurveDistance target;
        private final boolean charged;
        private final int hash;

        ColumnKey(int pose, RigidTransform m, CurveDistance target, boolean charged) {
            this.pose = pose;
            this.angle = Double.doubleToLongBits(m.angle());
            this.tx = Double.doubleToLongBits(m.tx());
            this.ty = Double.doubleToLongBits(m.ty());
            this.target = target;
            this.charged = charged;
            this.hash = java.util.Arrays.hashCode(new long[] {pose, angle, tx, ty,
                System.identityHashCode(target), charged ? 1 : 0});
        }

        @Override
        public int hashCode() {
            return hash;
        }

        @Override
        public boolean equals(Object o) {
            if (!(o instanceof ColumnKey)) {
                return false;
            }
            ColumnKey k = (ColumnKey) o;
            return pose == k.pose && angle == k.angle && tx == k.tx && ty == k.ty && target == k.target
                    && charged == k.charged;
        }
    }

    /** Fills column k of a cost matrix of {@link #costs}; each entry depends on part k alone. */
    private void column(int pose, RigidTransform[] t, int k, int[] otherLabels, double[] c, LastNearest near) {
        PointSet p = poses[pose];
        int stride = t.length, n = p.size();
        CurveDistance target = otherLabels == null ? curves[1 - pose] : curveOf(1 - pose, otherLabels, k);
        RigidTransform m = pose == 0 ? t[k] : t[k].inverse();
        ColumnKey key = target == null ? null : new ColumnKey(pose, m, target, chargedLabels);
        double[] made = key == null ? null : columns.get(key);
        if (made != null) {
            for (int i = 0; i < n; i++) {
                c[i * stride + k] = made[i];
            }
            return;
        }
        fillColumn(p, m, target, target == null ? null : near.of(pose, k, target, otherLabels == null, n), pose,
                c, stride, k);
        if (key != null) {
            double[] kept = new double[n];
            for (int i = 0; i < n; i++) {
                kept[i] = c[i * stride + k];
            }
            if (columnValues.addAndGet(n) > COLUMN_VALUES_KEPT) {
                columns.clear();
                columnValues.set(n);
            }
            columns.putIfAbsent(key, kept);
        }
    }

    /** The entries of one cost column, written to c[i * stride + k]. */
    private void fillColumn(PointSet p, RigidTransform m, CurveDistance target, int[] guess, int pose, double[] c,
            int stride, int k) {
        int n = p.size();
        for (int i = 0; i < n; i++) {
            double v = 1;
            if (target != null) {
                double x = p.x(i), y = p.y(i);
                double e = target.distanceAtMost(m.applyX(x, y), m.applyY(x, y), tau, guess, i);
                v = e < tau ? e * e / (tau * tau) : 1.0;
            }
            if (v >= 1 && chargedLabels
                    && silhouettes[1 - pose].encloses(m.applyX(p.x(i), p.y(i)), m.applyY(p.x(i), p.y(i)))) {
                v = HIDDEN_MARK;
            }
            c[i * stride + k] = v;
        }
    }


    /**
     * Marks the entry of a point its motion carries inside the other pose's
     * silhouette, far from every curve, in a charged labelling's cost
     * matrix: it counts as unexplained (1) in the residuals and the merge
     * test, and as the hidden charge in the labelling ({@link #labelCost}).
     */
    static final double HIDDEN_MARK = 2.0;

    /** What the labelling charges for a cost-matrix entry. */
    private double labelCost(double c) {
        return c == HIDDEN_MARK ? hiddenCharge : c;
    }

    private CurveDistance curveOf(int pose, int[] labels, int k) {
        int[] m = IntList.indicesOf(labels, k);
        return m.length == 0 ? null : partCurve(pose, m);
    }

    /** The curve of these points of a pose, {@code members} ascending, from the memo when made before. */
    private CurveDistance partCurve(int pose, int[] m) {
        MemoKey key = new MemoKey(new int[][] {m}, pose);
        CurveDistance c = partCurves.get(key);
        if (c == null) {
            c = curves[pose].subset(m);
            if (partCurvePoints.addAndGet(m.length) > (long) CURVE_POINTS_KEPT * (poses[0].size() + poses[1].size())) {
                partCurves.clear();
                partCurvePoints.set(m.length);
            }
            partCurves.putIfAbsent(key, c);
        }
        return c;
    }

    private double cost(CurveDistance target, double x, double y, RigidTransform m) {
        double e = target.distanceAtMost(m.applyX(x, y), m.applyY(x, y), tau);
        return e < tau ? e * e / (tau * tau) : 1.0;
    }

    /** Points without a part join the one whose motion explains them best against the whole other pose. */
    private void fillUnassigned(int[][] labels, RigidTransform[] t, boolean[] alive, int parts, LastNearest near) {
        for (int pose = 0; pose < 2; pose++) {
            boolean any = false;
            for (int l : labels[pose]) {
                any |= l <= 0 || !alive[l];
            }
            if (any) {
                label(pose, labels[pose], costs(pose, t, alive, null, near), alive, parts);
            }
        }
    }

    /** Iterated conditional modes; returns whether any label changed. */
    private boolean label(int pose, int[] labels, double[] cost, boolean[] alive, int parts) {
        int n = labels.length, stride = parts + 1;
        boolean changed = false;
        for (int i = 0; i < n; i++) {
            if (labels[i] <= 0 || !alive[labels[i]]) {
                labels[i] = cheapest(cost, i, stride, alive);
                changed = true;
            }
        }
        int[][] nb = neighbours[pose];
        int[] opp = opposite[pose];
        int[][] readers = dependents[pose];
        double[] votes = new double[stride];
        // A point whose own label and whose neighbours' labels are as they were at its last
        // visit would choose the same label again (the choice below is the cheapest, within
        // the tolerance, from where it stands), so after the first sweep only points next to
        // a move are visited: every sweep moves the same points as a full one.
        boolean[] stale = new boolean[n];
        Arrays.fill(stale, true);
        for (int sweep = 0; sweep < MAX_SWEEPS; sweep++) {
            int moves = 0;
            for (int i = 0; i < n; i++) {
                if (!stale[i]) {
                    continue;
                }
                stale[i] = false;
                Arrays.fill(votes, 0);
                for (int j : nb[i]) {
                    votes[labels[j]]++;
                }
                double weight = nb[i].length;
                if (opp != null && opp[i] >= 0) {
                    votes[labels[opp[i]]] += OPPOSITE_WEIGHT;
                    weight += OPPOSITE_WEIGHT;
                }
                double share = weight == 0 ? 0 : smoothing / weight;
                int best = labels[i];
                double bestCost = labelCost(cost[i * stride + best]) + share * (weight - votes[best]);
                for (int k = 1; k <= parts; k++) {
                    if (!alive[k] || k == best) {
                        continue;
                    }
                    double c = labelCost(cost[i * stride + k]) + share * (weight - votes[k]);
                    if (c < bestCost - 1e-12) {
                        bestCost = c;
                        best = k;
                    }
                }
                if (best != labels[i]) {
                    labels[i] = best;
                    moves++;
                    for (int r : readers[i]) {
                        stale[r] = true;
                    }
                }
            }
            if (moves == 0) {
                break;
            }
            changed = true;
        }
        return changed;
    }

    /** For each point, the points that read its label (see {@link #dependents}). */
    private static int[][] dependents(int[][] nb, int[] opp) {
        int n = nb.length;
        int[] count = new int[n];
        for (int i = 0; i < n; i++) {
            for (int j : nb[i]) {
                count[j]++;
            }
            if (opp != null && opp[i] >= 0) {
                count[opp[i]]++;
            }
        }
        int[][] out = new int[n][];
        for (int j = 0; j < n; j++) {
            out[j] = new int[count[j]];
            count[j] = 0;
        }
        for (int i = 0; i < n; i++) {
            for (int j : nb[i]) {
                out[j][count[j]++] = i;
            }
            if (opp != null && opp[i] >= 0) {
                out[opp[i]][count[opp[i]]++] = i;
            }
        }
        return out;
    }

    /** Point i's cheapest live part; there is always one (see nothingExplained, dissolve and merge). */
    private int cheapest(double[] cost, int i, int stride, boolean[] alive) {
        int best = -1;
        for (int k = 1; k < stride; k++) {
            if (alive[k] && (best < 0 || labelCost(cost[i * stride + k]) < labelCost(cost[i * stride + best]))) {
                best = k;
            }
        }
        return best;
    }

    /**
     * Merges the pair of parts whose union raises the total cost least, while
     * that rise is below the merge cost; returns whether any merged.
     */
    private boolean merge(int[][] labels, double[][] cost, boolean[] alive, int parts, int[] mapping,
            RigidTransform[] motions, LastNearest near) {
        boolean any = false;
        int stride = parts + 1;
        // What each pair's trial found. A merge changes only its own two parts: their labels,
        // motion and cost columns. Every other pair would find the same again, so only the pairs
        // of those two are tried anew (a fusion starts with each part twice and merges many).
        MergeTrial[] trials = new MergeTrial[stride * stride];
        while (true) {
            int ba = -1, bb = -1;
            double best = Double.POSITIVE_INFINITY;
            RigidTransform bestMotion = null;
            for (int a = 1; a <= parts; a++) {
                for (int b = a + 1; b <= parts; b++) {
                    if (!alive[a] || !alive[b]) {
                        continue;
                    }
                    MergeTrial trial = trials[a * stride + b];
                    if (trial == null) {
                        trial = trial(labels, cost, stride, a, b, motions);
                        trials[a * stride + b] = trial;
                    }
                    if (trial.rise < best) {
                        best = trial.rise;
                        ba = a;
                        bb = b;
                        bestMotion = trial.joint;
                    }
                }
            }
            if (ba < 0) {
                return any;
            }
            relabel(labels, ba, bb, mapping);
            alive[ba] = false;
            any = true;
            motions[bb] = bestMotion;
            for (int pose = 0; pose < 2; pose++) {
                // the same matrix costs() would make now: only columns ba (dead: zero) and bb change
                for (int i = 0, n = labels[pose].length; i < n; i++) {
                    cost[pose][i * stride + ba] = 0;
                }
                column(pose, motions, bb, labels[1 - pose], cost[pose], near);
            }
            for (int k = 1; k <= parts; k++) {
                trials[Math.min(k, ba) * stride + Math.max(k, ba)] = null;
                trials[Math.min(k, bb) * stride + Math.max(k, bb)] = null;
            }
        }
    }

    /** A pair's merge trial: the joint motion and the rise in cost, +infinity where the merge is ruled out. */
    private static final class MergeTrial {
        static final MergeTrial RULED_OUT = new MergeTrial(null, Double.POSITIVE_INFINITY);
        final RigidTransform joint;
        final double rise;

        MergeTrial(RigidTransform joint, double rise) {
            this.joint = joint;
            this.rise = rise;
        }
    }

    private MergeTrial trial(int[][] labels, double[][] cost, int stride, int a, int b, RigidTransform[] motions) {
        if (!alike(labels[0], a, b, motions[a], motions[b]) || (linkRadius > 0 && !near(labels[0], a, b))) {
            return MergeTrial.RULED_OUT;
        }
        // Pieces of one part, each fitted on its own, may disagree by a pixel: fit them
        // together, and merge when the union costs little more than the two apart.
        int[] u1 = union(labels[0], a, b), u2 = union(labels[1], a, b);
        RigidTransform joint = refit(u1, u2, motions[count(labels, a) >= count(labels, b) ? a : b]);
        double[] rise = rises(labels, cost, stride, a, b, u1, u2, joint);
        return rise == null ? MergeTrial.RULED_OUT : new MergeTrial(joint, rise[0]);
    }

    /**
     * Whether two parts' motions could be one: they move the parts' pose-1
     * points, by the median, less than ALIKE taus apart.
     */
    private boolean alike(int[] labels1, int a, int b, RigidTransform ta, RigidTransform tb) {
        int[] m = union(labels1, a, b);
        if (m.length == 0) {
            return false;
        }
        PointSet p = poses[0];
        double[] d = new double[m.length];
        for (int k = 0; k < m.length; k++) {
            double x = p.x(m[k]), y = p.y(m[k]);
            double dx = ta.applyX(x, y) - tb.applyX(x, y), dy = ta.applyY(x, y) - tb.applyY(x, y);
            d[k] = dx * dx + dy * dy; // squared: the median's order is the same, without a hypot per point
        }
        return Select.kth(d, d.length / 2) < (ALIKE * tau) * (ALIKE * tau);
    }

    /** Median disagreement of two motions, in taus, up to which a merge is tried. */
    static final double ALIKE = 4.0;

    private static int count(int[][] labels, int k) {
        int c = 0;
        for (int[] l : labels) {
            for (int v : l) {
                c += v == k ? 1 : 0;
            }
        }
        return c;
    }

    private static int[] union(int[] labels, int a, int b) {
        IntList m = new IntList();
        for (int i = 0; i < labels.length; i++) {
            if (labels[i] == a || labels[i] == b) {
                m.add(i);
            }
        }
        return m.toArray();
    }

    /**
     * What merging a and b under the joint motion costs: null when the merge
     * is ruled out, else {total rise}. The merge is allowed when the rise is
     * below the merge cost, or small for the points involved: under a tenth of
     * a fully unexplained point per point of the union, and under a quarter
     * per point of the smaller part. Two pieces of one part, fitted apart,
     * pass easily; a limb that turned by 10 degrees against its neighbour
     * leaves most of its points unexplained and does not.
     */
    private double[] rises(int[][] labels, double[][] cost, int stride, int a, int b, int[] u1, int[] u2,
            RigidTransform joint) {
        double[][] under = {setCost(0, u1, u2, joint), setCost(1, u2, u1, joint.inverse())};
        int[][] u = {u1, u2};
        double total = 0, riseA = 0, riseB = 0;
        int na = 0, nb = 0;
        for (int pose = 0; pose < 2; pose++) {
            for (int k = 0; k < u[pose].length; k++) {
                int i = u[pose][k], l = labels[pose][i];
                double r = under[pose][k] - Math.min(1, cost[pose][i * stride + l]);
                total += r;
                if (l == a) {
                    riseA += r;
                    na++;
                } else {
                    riseB += r;
                    nb++;
                }
            }
        }
        double small = na <= nb ? riseA : riseB;
        int nSmall = Math.min(na, nb);
        boolean cheap = total < mergeCost;
        boolean slight = total < UNION_RISE * (na + nb) && small < SMALL_RISE * nSmall;

        return cheap || slight ? new double[] {total} : null;
    }

    /** Largest rise per point of the union for a merge that is not cheap. */
    static final double UNION_RISE = 0.1;
    /** Largest rise per point of the smaller part for such a merge. */
    static final double SMALL_RISE = 0.25;

    /** Each point of {@code own} (of pose {@code pose}) under motion m, against the curve of {@code other}. */
    private double[] setCost(int pose, int[] own, int[] other, RigidTransform m) {
        double[] c = new double[own.length];
        if (other.length == 0) {
            Arrays.fill(c, 1);
            return c;
        }
        CurveDistance target = partCurve(1 - pose, other);
        PointSet p = poses[pose];
        for (int k = 0; k < own.length; k++) {
            c[k] = cost(target, p.x(own[k]), p.y(own[k]), m);
        }
        return c;
    }

    /** Dissolves parts with too few points in either pose; their points are relabelled next round. */
    private boolean dissolve(int[][] labels, boolean[] alive, int parts, int[] mapping) {
        int[][] count = new int[2][parts + 1];
        for (int pose = 0; pose < 2; pose++) {
            for (int l : labels[pose]) {
                count[pose][l]++;
            }
        }
        int living = 0;
        for (int k = 1; k <= parts; k++) {
            living += alive[k] ? 1 : 0;
        }
        boolean any = false;
        for (int k = 1; k <= parts && living > 1; k++) {
            if (alive[k] && (count[0][k] < minPart[0] || count[1][k] < minPart[1])) {
                alive[k] = false;
                living--;
                relabel(labels, k, 0, mapping);
                any = true;
            }
        }
        return any;
    }

    private static void relabel(int[][] labels, int from, int to, int[] mapping) {
        for (int[] l : labels) {
            for (int i = 0; i < l.length; i++) {
                if (l[i] == from) {
                    l[i] = to;
                }
            }
        }
        for (int k = 1; k < mapping.length; k++) {
            if (mapping[k] == from) {
                mapping[k] = to;
            }
        }
    }

    /**
     * Aligns part k's pose-1 points to the pose-2 curve of its pose-2 points
     * and back, trimmed at tau: closest points on the curve, not on the
     * samples, so that the fit does not pull towards where the hull happened
     * to be sampled.
     */
    private RigidTransform refit(int k, int[][] labels, RigidTransform start) {
        return refit(IntList.indicesOf(labels[0], k), IntList.indicesOf(labels[1], k), start);
    }

    private RigidTransform refit(int[] m1, int[] m2, RigidTransform start) {
        if (m1.length < 2 || m2.length < 2) {
            return start;
        }
        MemoKey key = MemoKey.of(new int[][] {m1, m2}, start);
        RigidTransform known = fits.get(key);
        if (known == null) {
            known = fitted(m1, m2, start);
            if (fitPoints.addAndGet(m1.length + m2.length) > FIT_POINTS_KEPT) {
                fits.clear();
                fitPoints.set(m1.length + m2.length);
            }
            fits.putIfAbsent(key, known);
        }
        return known;
    }

    /** The fit of {@link #refit(int[], int[], RigidTransform)}, made anew. */
    private RigidTransform fitted(int[] m1, int[] m2, RigidTransform start) {
        CurveDistance ca = partCurve(0, m1), cb = partCurve(1, m2);
        PointSet a = ca.points(), b = cb.points();
        int n = m1.length + m2.length;
        double[] ax = new double[n], ay = new double[n], bx = new double[n], by = new double[n], w = new double[n];
        double[] foot = new double[2];
        // each point's nearest sample of the last step: after a small step of the motion, most often its answer
        int[] nearA = new int[a.size()], nearB = new int[b.size()];
        java.util.Arrays.fill(nearA, -1);
        java.util.Arrays.fill(nearB, -1);
        RigidTransform t = start;
        double gate = 2 * tau, gate2 = gate * gate; // squared distances: no hypot per point
        for (int step = 0; step < FIT_STEPS; step++) {
            int used = 0;
            for (int i = 0; i < a.size(); i++) {
                double x = t.applyX(a.x(i), a.y(i)), y = t.applyY(a.x(i), a.y(i));
                nearA[i] = cb.footWithin(x, y, gate, foot, nearA[i]);
                double d2 = nearA[i] < 0 ? Double.POSITIVE_INFINITY
                        : (foot[0] - x) * (foot[0] - x) + (foot[1] - y) * (foot[1] - y);
                ax[used] = a.x(i);
                ay[used] = a.y(i);
                bx[used] = foot[0];
                by[used] = foot[1];
                w[used++] = d2 < gate2 ? 1 : 0;
            }
            RigidTransform inv = t.inverse();
            for (int j = 0; j < b.size(); j++) {
                double x = inv.applyX(b.x(j), b.y(j)), y = inv.applyY(b.x(j), b.y(j));
                nearB[j] = ca.footWithin(x, y, gate, foot, nearB[j]);
                double d2 = nearB[j] < 0 ? Double.POSITIVE_INFINITY
                        : (foot[0] - x) * (foot[0] - x) + (foot[1] - y) * (foot[1] - y);
                ax[used] = foot[0];
                ay[used] = foot[1];
                bx[used] = b.x(j);
                by[used] = b.y(j);
                w[used++] = d2 < gate2 ? 1 : 0;
            }
            RigidTransform next = Procrustes.fitWeighted(ax, ay, bx, by, w, used);
            if (next == null) {
                return t;
            }
            t = next;
        }
        return t;
    }

    private Result compact(int[][] labels, double[][] cost, RigidTransform[] t, boolean[] alive, int[] mapping,
            int parts) {
        int[] newId = new int[parts + 1];
        int count = 0;
        for (int k = 1; k <= parts; k++) {
            if (alive[k]) {
                newId[k] = ++count;
            }
        }
        RigidTransform[] motions = new RigidTransform[count + 1];
        double[] sum = new double[count + 1];
        int[] points = new int[count + 1];
        int explained = 0, total = 0, hidden = 0;
        double energy = 0;
        int stride = parts + 1;
        int[][] out = new int[2][];
        for (int pose = 0; pose < 2; pose++) {
            out[pose] = new int[labels[pose].length];
            for (int i = 0; i < labels[pose].length; i++) {
                int k = labels[pose][i];
                int id = newId[k];
                out[pose][i] = id;
                double c = Math.min(1, cost[pose][i * stride + k]);
                sum[id] += c * tau * tau;
                if (c >= 1) {
                    RigidTransform m = pose == 0 ? t[k] : t[k].inverse();
                    double x = poses[pose].x(i), y = poses[pose].y(i);
                    if (silhouettes[1 - pose].encloses(m.applyX(x, y), m.applyY(x, y))) {
                        hidden++;
                        energy += hiddenCharge;
                    } else {
                        energy += 1;
                    }
                } else {
                    energy += c;
                }
                points[id]++;
                explained += c < 1 ? 1 : 0;
                total++;
            }
            energy += BOUNDARY_WEIGHT * smoothing * boundary(pose, labels[pose]);
        }
        double[] residuals = new double[count + 1];
        for (int k = 1; k <= parts; k++) {
            if (alive[k]) {
                motions[newId[k]] = t[k];
                residuals[newId[k]] = Math.sqrt(sum[newId[k]] / Math.max(1, points[newId[k]]));
            }
        }
        int[] finalMapping = new int[parts + 1];
        for (int k = 1; k <= parts; k++) {
            finalMapping[k] = mapping[k] > 0 ? newId[mapping[k]] : 0;
        }
        int unlinked = unlinkedSets(labels, t, alive, parts);
        energy += JOINT_PENALTY * mergeCost * unlinked;
        return new Result(out[0], out[1], motions, residuals, total == 0 ? 0 : explained / (double) total,
                finalMapping, energy + mergeCost * count, unlinked, hidden, hiddenCharge);
    }


    /**
     * Share of the smoothing term that the energy counts: a segmentation that
     * cuts the hull into more pieces than another pays for the extra cuts.
     * The labelling itself weighs them fully; in the energy, half as much
     * paid best on the benchmark (docs/benchmarks.md), and weights from 0.1 to
     * 0.6 gave the same count of right pairs.
     */
    static final double BOUNDARY_WEIGHT = 0.5;

    /**
     * How many hull neighbours a point's opposite point (OppositePoints, the
     * other side of a limb) counts as when the point is labelled, so that the
     * two sides of a limb take the same part. On the benchmark
     * (docs/benchmarks.md) weights 2, 3 and 4 put 65, 66 and 62 pairs right,
     * against 64 without, and 15, 18 and 16 of the 20 test-data pairs,
     * against 16. Counted in the energy too, it paid less (65 at 3).
     */
    static final double OPPOSITE_WEIGHT = 3;

    /**
     * What the energy charges, in parts' prices, for each set of parts that
     * no joint links to the rest. On the benchmark (docs/benchmarks.md) 1 and
     * 2 put 65 pairs right, against 66 without but with a higher mean
     * accuracy; 1 put 19 of the 20 test-data pairs right, against 18.
     */
    static final double JOINT_PENALTY = 1;
    /** Below this disagreement at their contact, in taus, two touching parts' motions always count as linked. */
    static final double JOINT_AGREEMENT = 2;

    /** See {@link UnlinkedSets#count}. */
    private int unlinkedSets(int[][] labels, RigidTransform[] t, boolean[] alive, int parts) {
        return UnlinkedSets.count(labels, t, alive, parts, poses, neighbours, thickness, JOINT_AGREEMENT * tau);
    }

    /** The smoothing term of a labelling: for each point, the share of its neighbours with another label. */
    private double boundary(int pose, int[] labels) {
        int[][] nb = neighbours[pose];
        double sum = 0;
        for (int i = 0; i < labels.length; i++) {
            if (nb[i].length == 0) {
                continue;
            }
            int other = 0;
            for (int j : nb[i]) {
                other += labels[j] != labels[i] ? 1 : 0;
            }
            sum += other / (double) nb[i].length;
        }
        return sum;
    }

    /** Up to {@link #MAX_NEIGHBOURS} nearest points within {@code radius} of each point, as arrays. */
    private static int[][] neighbourLists(PointSet p, double radius) {
        Neighbourhoods nb = Neighbourhoods.build(p, MAX_NEIGHBOURS, radius);
        int[][] out = new int[p.size()][];
        for (int i = 0; i < out.length; i++) {
            out[i] = new int[nb.count(i)];
            for (int m = 0; m < out[i].length; m++) {
                out[i][m] = nb.neighbour(i, m);
            }
        }
        return out;
    }
}
