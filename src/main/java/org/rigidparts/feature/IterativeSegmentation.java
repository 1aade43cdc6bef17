package org.rigidparts.feature;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import org.rigidparts.core.GridIndex;
import org.rigidparts.core.IntList;
import org.rigidparts.core.MemoKey;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RegionGrowing;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.core.StageTimer;

/**
 * The iterative segmentation of thesis Algorithm 4.1. RANSAC on feature
 * matches finds the largest rigid part; from each part found, the unassigned
 * clusters that touch it are paired across the poses by their joints and
 * detected by joint rotation, depth first (a stack, as in the thesis). When
 * no linked cluster is left, RANSAC runs again on what is unassigned. Every
 * round assigns points or ends the search, so it terminates on every input.
 */
final class IterativeSegmentation {
    /** RANSAC restarts on left-over clusters before giving up. */
    static final int MAX_RESTARTS = 20;

    private final PointSet o1;
    private final PointSet o2;
    private final Descriptors d1;
    private final Descriptors d2;
    private final SegmentationOptions options;
    private final double r;
    private final double scale;
    private final double growRadius;
    private final double adjacency;
    private final double jointMatchDistance;
    private final double pivotReach;
    private final int minPart1;
    private final int minPart2;
    private final int[] labels1;
    private final int[] labels2;
    private final List<DetectedPart> parts = new ArrayList<>();
    private final Set<String> tried = new HashSet<>();
    private final FeatureDiagnostics diagnostics;
    private final StageTimer timer;

    /** Which first largest rigid part to start from: 0 the best, k the k-th alternative. */
    private final int variant;
    private final Shared shared;
    private boolean variantFound;

    IterativeSegmentation(PointSet o1, PointSet o2, Descriptors d1, Descriptors d2, SegmentationOptions options,
            double r, double scale, FeatureDiagnostics diagnostics, StageTimer timer) {
        this(o1, o2, d1, d2, options, r, scale, diagnostics, timer, 0, new Shared());
    }

    /**
     * @param variant 0 starts from RANSAC's best first part, k from its k-th
     *        alternative (see LrpRansac.Result#alternatives)
     */
    IterativeSegmentation(PointSet o1, PointSet o2, Descriptors d1, Descriptors d2, SegmentationOptions options,
            double r, double scale, FeatureDiagnostics diagnostics, StageTimer timer, int variant, Shared shared) {
        this.variant = variant;
        this.shared = shared;
        this.o1 = o1;
        this.o2 = o2;
        this.d1 = d1;
        this.d2 = d2;
        this.options = options;
        this.r = r;
        this.scale = scale;
        this.growRadius = options.growRadius(r);
        this.adjacency = options.adjacencyRadius(r);
        this.jointMatchDistance = 2 * options.featureRadius(r, scale);
        this.pivotReach = 2 * options.featureRadius(r, scale);
        this.minPart1 = options.minPartPoints(o1.size());
        this.minPart2 = options.minPartPoints(o2.size());
        this.labels1 = new int[o1.size()];
        this.labels2 = new int[o2.size()];
        this.diagnostics = diagnostics;
        this.timer = timer;
    }

    /** A first part given instead of RANSAC's: {members1, members2} with its motion; null for none. */
    private int[][] seedMembers;
    private RigidTransform seedMotion;

    /** Starts the discovery from the given part instead of RANSAC's first one. */
    IterativeSegmentation seededWith(int[] members1, int[] members2, RigidTransform motion) {
        this.seedMembers = new int[][] {members1, members2};
        this.seedMotion = motion;
        return this;
    }

    List<DetectedPart> run() {
        CountingRandom rng = new CountingRandom(options.seed());
        // past the time limit no part is added after the first
        for (int restart = 0; restart <= MAX_RESTARTS && (restart == 0 || !timer.outOfTime()); restart++) {
            DetectedPart lrp = restart == 0 && seedMembers != null
                    ? addPart(seedMembers[0], seedMembers[1], seedMotion, 0, null)
                    : largestRigidPart(rng, restart == 0 && seedMembers == null);
            if (lrp == null) {
                break;
            }
            timer.begin("Part detection", 0.6);
            Deque<DetectedPart> stack = new ArrayDeque<>();
            stack.push(lrp);
            while (!stack.isEmpty() && !timer.outOfTime()) {
                DetectedPart linked = detectLinked(stack.peek());
                if (linked == null) {
                    stack.pop();
                } else {
                    stack.push(linked);
                }
            }
        }
        return parts;
    }

    /** Whether the run started from the variant asked for; false when RANSAC had no such alternative. */
    boolean variantFound() {
        return variantFound;
    }

    int[] labels(int pose) {
        return pose == 1 ? labels1 : labels2;
    }

    /** Thesis 4.2.4-4.2.5: reciprocal feature matches among the unassigned points, then RANSAC. */
    private DetectedPart largestRigidPart(CountingRandom rng, boolean first) {
        timer.begin("Matching", 0.3);
        int[] cand1 = unassignedInClusters(o1, labels1, minPart1);
        int[] cand2 = unassignedInClusters(o2, labels2, minPart2);
        if (cand1.length < minPart1 || cand2.length < minPart2) {
            return null;
        }
        Search search = first && shared.first != null ? shared.first : remembered(cand1, cand2, rng, first);
        if (first && shared.first == null) {
            shared.first = search; // set by the first run only; the runs from runners-up read it
        }
        Subset src = search.src, dst = search.dst;
        LrpRansac.Result res = search.result;
        if (res == null) {
            return null;
        }
        RigidTransform motion = res.transform;
        Overlap found = res.overlap;
        if (first && variant > 0) {
            if (res.alternatives.size() < variant) {
                return null;
            }
            motion = res.alternatives.get(variant - 1);
            found = options.largestOverlapOnly() ? Overlap.of(src, dst, motion, options.ransacOverlap(r), growRadius)
                    : Overlap.meaningful(src, dst, motion, options.ransacOverlap(r), growRadius, minPart1, minPart2);
        }
        if (first) {
            variantFound = true;
        }
        Overlap o = options.erodeOverlaps() ? found.eroded(src, dst, erosion(options.ransacOverlap(r))) : found;
        if (o.cluster1.length < minPart1 || o.cluster2.length < minPart2) {
            return null;
        }
        return addPart(members(src, o.cluster1), members(dst, o.cluster2), motion, 0, null);
    }

    /** One RANSAC search for a largest rigid part: the candidates it ran on and its result. */
    static final class Search {
        final Subset src;
        final Subset dst;
        final LrpRansac.Result result;

        Search(Subset src, Subset dst, LrpRansac.Result result) {
            this.src = src;
            this.dst = dst;
            this.result = result;
        }
    }

    /**
     * What runs from different first parts share: the first search, which
     * is the same for all of them and the most costly step.
     */
    static final class Shared {
        Search first;
        /** The distances of every histogram pair, made at the first matching; null when too large. */
        DistanceTable distances;
        boolean distancesTried;
        /** Every search made so far, by its inputs; runs side by side share it. */
        final java.util.concurrent.ConcurrentHashMap<MemoKey, Remembered> searches =
                new java.util.concurrent.ConcurrentHashMap<>();
        /**
         * Every joint rotation made so far, by its inputs: runs that find the same parent and
         * cluster ask for the same rotation (101 of puppet-arms-dense's 170).
         */
        final java.util.concurrent.ConcurrentHashMap<MemoKey, Rotation> rotations =
                new java.util.concurrent.ConcurrentHashMap<>();
        /**
         * The limb splits of the last stages, made once: both searches, at either hidden
         * charge, finish many of the same parts, and a split's proposal does not depend on the
         * charge (each of ArticulatedBody3's 9 parts was proposed twice).
         */
        private LimbSplits limbSplits;

        /** Each pose's links at the grow radius, made once (see #growLinks). */
        private final RegionGrowing.Links[] growLinks = new RegionGrowing.Links[2];

        synchronized RegionGrowing.Links growLinks(int pose, java.util.function.Supplier<RegionGrowing.Links> make) {
            if (growLinks[pose] == null) {
                growLinks[pose] = make.get();
            }
            return growLinks[pose];
        }

        synchronized LimbSplits limbSplits(java.util.function.Supplier<LimbSplits> make) {
            if (limbSplits == null) {
                limbSplits = make.get();
            }
            return limbSplits;
        }
    }

    /**
     * The search on these candidates, from the memo when a run of this pair
     * made it before from the same state of its random numbers: the runs
     * from runners-up, the reseeding and the second searches repeat many of
     * one another's searches. The generator is then moved on by as many
     * draws as the search took, so every result is the same as without the
     * memo.
     */
    private Search remembered(int[] cand1, int[] cand2, CountingRandom rng, boolean first) {
        // the candidates and how many draws the run's generator had made (exact as a double below 2^53)
        MemoKey key = new MemoKey(new int[][] {cand1, cand2}, (double) rng.draws());
        Remembered known = shared.searches.get(key);
        if (known != null) {
            rng.skip(known.draws);
            return known.search;
        }
        long before = rng.draws();
        Search search = search(cand1, cand2, rng, first);
        shared.searches.putIfAbsent(key, new Remembered(search, rng.draws() - before));
        return search;
    }

    private static final class Remembered {
        final Search search;
        final long draws;

        Remembered(Search search, long draws) {
            this.search = search;
            this.draws = draws;
        }
    }

    /**
     * A generator that counts its draws, so that a remembered search can move
     * it on by as many. It mirrors the state of java.util.Random's linear
     * congruential generator (its constants are part of Random's contract),
     * so a skip of n draws is one jump of the state, not n draws: a search
     * may have drawn several hundred thousand numbers.
     */
    static final class CountingRandom extends Random {
        private static final long serialVersionUID = 1L;
        private static final long MULTIPLIER = 0x5DEECE66DL;
        private static final long ADDEND = 0xBL;
        private static final long MASK = (1L << 48) - 1;
        private long draws;
        private long state;

        CountingRandom(long seed) {
            super(seed);
            state = (seed ^ MULTIPLIER) & MASK;
        }

        @Override
        protected int next(int bits) {
            draws++;
            state = (state * MULTIPLIER + ADDEND) & MASK;
            return super.next(bits);
        }

        long draws() {
            return draws;
        }

        /** Moves on as if {@code n} more draws had been made. */
        void skip(long n) {
            // the n-th power of the step x -> M x + A, by squaring; all arithmetic modulo 2^48
            long a = 1, c = 0, stepA = MULTIPLIER, stepC = ADDEND;
            for (long k = n; k > 0; k >>= 1) {
                if ((k & 1) != 0) {
                    a = (a * stepA) & MASK;
                    c = (c * stepA + stepC) & MASK;
                }
                stepC = ((stepA + 1) * stepC) & MASK;
                stepA = (stepA * stepA) & MASK;
            }
            state = (a * state + c) & MASK;
            setSeed(state ^ MULTIPLIER); // setSeed scrambles with the multiplier, so this sets the state itself
            draws += n;
        }
    }

    private Search search(int[] cand1, int[] cand2, Random rng, boolean first) {
        HistogramDistance distance = HistogramDistance.parse(options.histogramDistance());
        int[] m1 = options.uniqueHistograms() ? FeatureMatcher.unique(d1.histograms, cand1, d1.bins, distance) : cand1;
        int[] m2 = options.uniqueHistograms() ? FeatureMatcher.unique(d2.histograms, cand2, d2.bins, distance) : cand2;
        if (!shared.distancesTried) {
            shared.distancesTried = true;
            shared.distances = DistanceTable.of(d1, d2, distance);
        }
        Correspondences cs = shared.distances != null ? FeatureMatcher.reciprocal(m1, m2, shared.distances)
                : FeatureMatcher.reciprocal(d1.histograms, m1, d2.histograms, m2, d1.bins, distance);
        Subset src = new Subset(o1, cand1, growRadius);
        Subset dst = new Subset(o2, cand2, growRadius);
        Correspondences slots = toSlots(cs, o1.size(), cand1, o2.size(), cand2);

        timer.begin("RANSAC", 0.4);
        // with the thesis's "largest cluster only", a cluster must hold all the part's points: no floor
        int floor1 = options.largestOverlapOnly() ? Integer.MAX_VALUE : minPart1;
        int floor2 = options.largestOverlapOnly() ? Integer.MAX_VALUE : minPart2;
        LrpRansac ransac = new LrpRansac(options.ransacOverlap(r), growRadius, options.featureRadius(r, scale),
                options.ransacConfidence(), options.ransacMaxIterations(), r, floor1, floor2);
        java.util.List<RigidTransform> extra = java.util.Collections.emptyList();
        if (options.patchHypotheses()) {
            timer.begin("Patch hypotheses", 0.35);
            double feature = options.featureRadius(r, scale);
            extra = new PatchAlignment(2 * feature, options.ransacOverlap(r), Math.max(r, 3.0))
                    .hypotheses(src, tangents(d1.normals, cand1), dst, tangents(d2.normals, cand2));
            timer.begin("RANSAC", 0.4);
        }
        dst.bound(options.ransacOverlap(r)); // RANSAC scores hundreds of motions onto these points
        src.links(growRadius); // and grows the overlap of each over these
        LrpRansac.Result res = ransac.run(src, dst, slots, rng, extra);
        if (first) {
            diagnostics.matchSource = sourcesOf(cs);
            diagnostics.matchTarget = targetsOf(cs);
            if (res != null) {
                diagnostics.inlierSource = pick(slots, res.inliers, src.members, true);
                diagnostics.inlierTarget = pick(slots, res.inliers, dst.members, false);
                diagnostics.ransacIterations = res.iterations;
            }
        }
        return new Search(src, dst, res);
    }

    /**
     * Thesis 4.2.6-4.2.7: pair the unassigned clusters touching {@code p} by
     * reciprocal closest joints, and detect the first untried pair by joint
     * rotation. Returns the new part, or null when no pair is left.
     */
    private DetectedPart detectLinked(DetectedPart p) {
        while (true) {
            List<int[]> c1 = clusters(o1, labels1, minPart1);
            List<int[]> c2 = clusters(o2, labels2, minPart2);
            PointSet p1 = o1.subset(p.members1), p2 = o2.subset(p.members2);
            GridIndex i1 = new GridIndex(p1, Math.max(1.0, adjacency)), i2 = new GridIndex(p2, Math.max(1.0, adjacency));
            List<double[]> j1 = contacts(c1, o1, p1, i1);
            List<double[]> j2 = contacts(c2, o2, p2, i2);
            int[] pair = bestPair(p, c1, j1, c2, j2);
            if (pair == null) {
                return null;
            }
            double[] ja = j1.get(pair[0]), jb = j2.get(pair[1]);
            int[] a = c1.get((int) ja[3]), b = c2.get((int) jb[3]);
            tried.add(key(p, a, ja, b, jb));
            DetectedPart q = rotateIntoPlace(p, a, ja, b, jb);
            if (q != null) {
                return q;
            }
        }
    }

    private DetectedPart rotateIntoPlace(DetectedPart parent, int[] a, double[] ja, int[] b, double[] jb) {
        if ("overlap".equals(options.jointSearch())) {
            // beyond the pair and the options, which one Shared never mixes
            MemoKey key = MemoKey.of(new int[][] {a, b, parent.members1}, parent.motion, ja[0], ja[1]);
            Rotation known = shared.rotations.get(key);
            if (known == null) {
                known = rotation(new Subset(o1, a, growRadius), new Subset(o2, b, growRadius), ja, parent);
                shared.rotations.putIfAbsent(key, known);
            }
            LinkedPartSearch.Result res = known.result;
            RigidTransform t = res.transform;
            Overlap o = known.overlap;
            double qx = parent.motion.applyX(res.pivotX, res.pivotY), qy = parent.motion.applyY(res.pivotX, res.pivotY);
            boolean ok = o.cluster1.length >= minPart1 && o.cluster2.length >= minPart2;
            diagnostics.rotations.add(new FeatureDiagnostics.Rotation(parent.id, ok ? parts.size() + 1 : 0, res.pivotX,
                    res.pivotY, qx, qy, new double[] {res.angle}, new double[] {res.cost}, res.angle,
                    parent.motion.angle()));
            if (!ok) {
                return null;
            }
            return addPart(members(a, o.cluster1), members(b, o.cluster2), t, parent.id,
                    new double[] {res.pivotX, res.pivotY, qx, qy});
        }
        Subset src = new Subset(o1, a, growRadius);
        Subset dst = new Subset(o2, b, growRadius);
        boolean greedy = "greedy".equals(options.jointSearch());
        JointRotation jr = new JointRotation(options.minJointWeight(), greedy);
        // The thesis rotates about the two contact estimates. A joint is fixed in its parent,
        // though, so we search for the pivot near the pose-1 estimate that the parent's motion
        // carries onto the pose-2 cluster (see JointRotation); the greedy, thesis-like mode keeps
        // the two estimates.
        JointRotation.Result rot = greedy
                ? jr.run(src.points, ja[0], ja[1], dst.points, dst.index, jb[0], jb[1])
                : jr.run(src.points, ja[0], ja[1], parent.motion, dst.points, dst.index, pivotReach);
        RigidTransform t = rot.transform;
        Overlap o = options.largestOverlapOnly() ? Overlap.of(src, dst, t, options.jointOverlap(r), growRadius)
                : Overlap.meaningful(src, dst, t, options.jointOverlap(r), growRadius, minPart1, minPart2);
        if (options.erodeOverlaps()) {
            o = o.eroded(src, dst, erosion(options.jointOverlap(r)));
        }
        diagnostics.rotations.add(new FeatureDiagnostics.Rotation(parent.id, o.cluster1.length >= minPart1
                && o.cluster2.length >= minPart2 ? parts.size() + 1 : 0, rot.j1x, rot.j1y, rot.j2x, rot.j2y,
                rot.pathAngles, rot.pathErrors, rot.angle, parent.motion.angle()));
        if (o.cluster1.length < minPart1 || o.cluster2.length < minPart2) {
            return null;
        }
        return addPart(members(src, o.cluster1), members(dst, o.cluster2), t, parent.id,
                new double[] {rot.j1x, rot.j1y, rot.j2x, rot.j2y});
    }

    /**
     * Pose-1 and pose-2 contacts (indices into j1 and j2) that are each
     * other's closest, once the pose-1 contact is moved by the parent's motion
     * (thesis 4.2.6), and not tried before; the pair with the largest pose-1
     * cluster first, then the one with the most contact points.
     */
    private int[] bestPair(DetectedPart p, List<int[]> c1, List<double[]> j1, List<int[]> c2, List<double[]> j2) {
        int[] best = null;
        double bestSize = -1, bestContacts = -1;
        for (int a = 0; a < j1.size(); a++) {
            double[] ja = j1.get(a);
            double x = p.motion.applyX(ja[0], ja[1]), y = p.motion.applyY(ja[0], ja[1]);
            int b = closest(x, y, j2);
            if (b < 0 || Math.hypot(j2.get(b)[0] - x, j2.get(b)[1] - y) > jointMatchDistance) {
                continue;
            }
            double[] jb = j2.get(b);
            int[] ca = c1.get((int) ja[3]), cb = c2.get((int) jb[3]);
            if (closestBack(jb, j1, p.motion) != a || tried.contains(key(p, ca, ja, cb, jb))) {
                continue;
            }
            if (ca.length > bestSize || (ca.length == bestSize && ja[2] > bestContacts)) {
                bestSize = ca.length;
                bestContacts = ja[2];
                best = new int[] {a, b};
            }
        }
        return best;
    }

    private static int closest(double x, double y, List<double[]> joints) {
        int best = -1;
        double bestD = Double.POSITIVE_INFINITY;
        for (int k = 0; k < joints.size(); k++) {
            double d = Math.hypot(joints.get(k)[0] - x, joints.get(k)[1] - y);
            if (d < bestD) {
                bestD = d;
                best = k;
            }
        }
        return best;
    }

    private static int closestBack(double[] j, List<double[]> joints1, RigidTransform t) {
        int best = -1;
        double bestD = Double.POSITIVE_INFINITY;
        for (int k = 0; k < joints1.size(); k++) {
            double[] q = joints1.get(k);
            double x = t.applyX(q[0], q[1]), y = t.applyY(q[0], q[1]);
            double d = Math.hypot(j[0] - x, j[1] - y);
            if (d < bestD) {
                bestD = d;
                best = k;
            }
        }
        return best;
    }

    /** Per contact place of every cluster: {x, y, contacts, cluster index}. */
    private List<double[]> contacts(List<int[]> clusters, PointSet o, PointSet part, GridIndex partIndex) {
        List<double[]> j = new ArrayList<>();
        for (int k = 0; k < clusters.size(); k++) {
            PointSet c = o.subset(clusters.get(k));
            if (contactSites) {
                for (double[] s : ContactJoint.sites(c, part, partIndex, adjacency, SITE_LINK * pivotReach)) {
                    j.add(new double[] {s[0], s[1], s[2], k});
                }
            } else {
                double[] s = ContactJoint.estimate(c, part, partIndex, adjacency);
                if (s != null) {
                    j.add(new double[] {s[0], s[1], s[2], k});
                }
            }
        }
        return j;
    }

    /**
     * Contacts closer than this many pivot reaches belong to one place. The
     * pivot search looks a reach around its estimate, so the two sides of one
     * limb (a limb's width apart) give one place; limbs whose joints lie
     * further apart give one each. On the benchmark (docs/benchmarks.md)
     * 0.25, 0.5, 0.75 and 1 put 76, 78, 77 and 76 pairs right; over seeds 1
     * and 2 together 0.75 put the most right.
     */
    static final double SITE_LINK = 0.75;
    private boolean contactSites;

    /** Links each contact place of a cluster on its own (see ContactJoint#sites) instead of their mean. */
    IterativeSegmentation withContactSites() {
        contactSites = true;
        return this;
    }

    private static String key(DetectedPart p, int[] a, double[] ja, int[] b, double[] jb) {
        return p.id + ":" + a[0] + ":" + a.length + ":" + Math.round(ja[0]) + ":" + Math.round(ja[1]) + ":" + b[0]
                + ":" + b.length + ":" + Math.round(jb[0]) + ":" + Math.round(jb[1]);
    }

    /**
     * How far the overlap is eroded from the rest of its cluster: within
     * tau / sin(20 degrees), about 3 tau, of a joint, a neighbour turned by 20
     * degrees still lies within tau.
     */
    private static double erosion(double tau) {
        return tau / Math.sin(Math.toRadians(20));
    }

    private DetectedPart addPart(int[] m1, int[] m2, RigidTransform motion, int parent, double[] joint) {
        int id = parts.size() + 1;
        for (int i : m1) {
            labels1[i] = id;
        }
        for (int i : m2) {
            labels2[i] = id;
        }
        DetectedPart p = new DetectedPart(id, m1, m2, motion, parent, joint);
        parts.add(p);
        return p;
    }

    /**
     * The links of each pose at the grow radius (see RegionGrowing.Links),
     * made at the pair's first clustering for every run of it: each part
     * found clusters the unassigned points again.
     */
    private RegionGrowing.Links growLinks(PointSet o) {
        int pose = o == o1 ? 0 : o == o2 ? 1 : -1;
        java.util.function.Supplier<RegionGrowing.Links> make =
                () -> RegionGrowing.Links.of(o, new GridIndex(o, Math.max(1.0, growRadius)), growRadius);
        return pose < 0 ? make.get() : shared.growLinks(pose, make);
    }

    /** Unassigned points grouped into clusters of at least {@code min} points (thesis 4.2.6). */
    private List<int[]> clusters(PointSet o, int[] labels, int min) {
        boolean[] mask = new boolean[o.size()];
        for (int i = 0; i < mask.length; i++) {
            mask[i] = labels[i] == 0;
        }
        RegionGrowing.Components c = RegionGrowing.grow(growLinks(o), mask);
        List<IntList> members = new ArrayList<>();
        for (int k = 0; k < c.count(); k++) {
            members.add(new IntList());
        }
        for (int i = 0; i < o.size(); i++) {
            int k = c.componentOf(i);
            if (k >= 0) {
                members.get(k).add(i);
            }
        }
        List<int[]> out = new ArrayList<>();
        for (IntList m : members) {
            if (m.size() >= min) {
                out.add(m.toArray());
            }
        }
        return out;
    }

    private int[] unassignedInClusters(PointSet o, int[] labels, int min) {
        IntList all = new IntList();
        for (int[] c : clusters(o, labels, min)) {
            all.addAll(c);
        }
        int[] a = all.toArray();
        java.util.Arrays.sort(a);
        return a;
    }

    /** The joint rotation of thesis 4.2.7 by LinkedPartSearch and the overlap it leaves. */
    private Rotation rotation(Subset src, Subset dst, double[] ja, DetectedPart parent) {
        double tau = options.jointOverlap(r);
        LinkedPartSearch.Result res = new LinkedPartSearch(tau, options.minJointWeight()).run(src, dst, ja[0], ja[1],
                parent.motion, new Subset(o1, parent.members1, growRadius), pivotReach, pivotReach / 2);
        Overlap o = options.largestOverlapOnly() ? Overlap.of(src, dst, res.transform, tau, growRadius)
                : Overlap.meaningful(src, dst, res.transform, tau, growRadius, minPart1, minPart2);
        if (options.erodeOverlaps()) {
            o = o.eroded(src, dst, erosion(tau));
        }
        return new Rotation(res, o);
    }

    /** A joint rotation's outcome, the same for every run that asks with the same inputs. */
    private static final class Rotation {
        final LinkedPartSearch.Result result;
        final Overlap overlap;

        Rotation(LinkedPartSearch.Result result, Overlap overlap) {
            this.result = result;
            this.overlap = overlap;
        }
    }

    private static int[] members(Subset s, int[] slots) {
        return members(s.members, slots);
    }

    /** The pose's indices of these slots of {@code members}, ascending. */
    private static int[] members(int[] members, int[] slots) {
        int[] m = new int[slots.length];
        for (int k = 0; k < slots.length; k++) {
            m[k] = members[slots[k]];
        }
        java.util.Arrays.sort(m);
        return m;
    }

    private static Correspondences toSlots(Correspondences cs, int n1, int[] cand1, int n2, int[] cand2) {
        int[] slot1 = new int[n1], slot2 = new int[n2];
        for (int k = 0; k < cand1.length; k++) {
            slot1[cand1[k]] = k;
        }
        for (int k = 0; k < cand2.length; k++) {
            slot2[cand2[k]] = k;
        }
        int[] s = new int[cs.size()], t = new int[cs.size()];
        for (int k = 0; k < cs.size(); k++) {
            s[k] = slot1[cs.source(k)];
            t[k] = slot2[cs.target(k)];
        }
        return new Correspondences(s, t);
    }

    static double[] tangents(Normals normals, int[] members) {
        double[] t = new double[members.length];
        for (int k = 0; k < members.length; k++) {
            t[k] = Math.atan2(normals.y(members[k]), normals.x(members[k])) + Math.PI / 2;
        }
        return t;
    }

    private static int[] sourcesOf(Correspondences cs) {
        int[] s = new int[cs.size()];
        for (int k = 0; k < s.length; k++) {
            s[k] = cs.source(k);
        }
        return s;
    }

    private static int[] targetsOf(Correspondences cs) {
        int[] t = new int[cs.size()];
        for (int k = 0; k < t.length; k++) {
            t[k] = cs.target(k);
        }
        return t;
    }

    private static int[] pick(Correspondences slots, int[] inliers, int[] members, boolean source) {
        int[] out = new int[inliers.length];
        for (int k = 0; k < inliers.length; k++) {
            out[k] = members[source ? slots.source(inliers[k]) : slots.target(inliers[k])];
        }
        return out;
    }
}
