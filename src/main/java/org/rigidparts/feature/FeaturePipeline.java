package org.rigidparts.feature;

import java.util.ArrayList;
import java.util.List;
import org.rigidparts.core.Confidence;
import org.rigidparts.core.CurveDistance;
import org.rigidparts.core.Deadline;
import org.rigidparts.core.GridIndex;
import org.rigidparts.core.Icp;
import org.rigidparts.core.IntList;
import org.rigidparts.core.Joint;
import org.rigidparts.core.Part;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.PreparedPair;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.core.StageTimer;
import org.rigidparts.linear.JointEstimator;
import org.rigidparts.refine.GlobalRefinement;

/**
 * The feature-based approach of thesis chapter 4: normals, FPFH, reciprocal
 * matching, RANSAC for the largest rigid part, then linked parts by joint
 * rotation (Algorithm 4.1).
 */
public final class FeaturePipeline {
    public static final String NAME = "feature";

    private FeaturePipeline() {
    }

    public static Segmentation run(PointSet pose1, PointSet pose2, SegmentationOptions options,
            ProgressListener progress) {
        return analyse(pose1, pose2, options, progress).segmentation();
    }

    /** The segmentation together with what the stages saw. */
    public static FeatureResult analyse(PointSet pose1, PointSet pose2, SegmentationOptions options,
            ProgressListener progress) {
        StageTimer timer = new StageTimer(progress, Deadline.in(options.timeLimitSeconds()));
        timer.begin("Removing noise", 0.0);
        // the working set comes from the centre lines of thick pens; the thesis's own method
        // (working points 0) works on every point as given
        PreparedPair cleaned = PreparedPair.prepare(pose1, pose2, options);
        cleaned = options.workingPoints() > 0 ? cleaned.centred() : cleaned;
        PreparedPair prep = cleaned.thinned(options.workingPoints());
        double r = prep.resolution(), scale = prep.scale();
        PointSet o1 = prep.object(1), o2 = prep.object(2);

        Descriptors d1 = Descriptors.compute(o1, options, r, scale, timer, 0.05);
        Descriptors d2 = Descriptors.compute(o2, options, r, scale, timer, 0.15);
        FeatureDiagnostics diagnostics = new FeatureDiagnostics();
        IterativeSegmentation.Shared shared = new IterativeSegmentation.Shared();
        IterativeSegmentation seg = new IterativeSegmentation(o1, o2, d1, d2, options, r, scale, diagnostics, timer,
                0, shared);
        List<DetectedPart> detected = seg.run();

        timer.begin(REFINING, 0.9);
        int[] labels1 = seg.labels(1), labels2 = seg.labels(2);
        RigidTransform[] motions;
        List<Part> parts = new ArrayList<>();
        List<Joint> joints;
        Refined refined = null;
        if (options.refine() && !detected.isEmpty()) {
            GlobalRefinement g = refinement(o1, o2, options, r);
            double tau = g.tau();
            refined = bothWays(g, o1, o2, d1, d2, detected, labels1, labels2, options, r, scale, tau, timer, shared);
            // The same search once more with hidden points charged less, judged at that charge: a
            // cheap hidden point misleads the search's own choices but judges finished results better.
            if (LENIENT_HIDDEN != g.hiddenCharge() && !timer.outOfTime()) {
                Refined lenient = bothWays(g.withHiddenCharge(LENIENT_HIDDEN), o1, o2, d1, d2, detected, labels1,
                        labels2, options, r, scale, tau, timer, shared);
                if (lenient.result.energyAt(LENIENT_HIDDEN) < refined.result.energyAt(LENIENT_HIDDEN)) {
                    refined = lenient;
                }
            }
            timer.begin("Last relabelling", 0.95);
            refined = relabelledAtJudgedCharge(g, o1, refined);
            timer.begin(REFINING, 0.95);
            // parts the discovery found by a RANSAC restart hang on no link yet
            refined = linkedByContact(o1, refined, 2 * options.growRadius(r));
        }
        // the polish labels the points of a finer set, every point up to POLISH_FACTOR working sets
        PreparedPair labelled = prep;
        if (refined != null && prep != cleaned) {
            timer.begin("Full-resolution polish", 0.97);
            labelled = cleaned.thinned(POLISH_FACTOR * options.workingPoints());
            refined = polish(prep, labelled, refined, options);
        }
        if (refined != null) {
            labels1 = refined.result.labels1;
            labels2 = refined.result.labels2;
            motions = refined.result.motions;
            for (int k = 1; k < motions.length; k++) {
                parts.add(new Part(k, count(labels1, k), count(labels2, k), motions[k], refined.result.residuals[k]));
            }
            joints = refined.joints;
        } else {
            Icp icp = new Icp(options.icpIterations(), options.matchTrim());
            motions = new RigidTransform[detected.size() + 1];
            for (DetectedPart p : detected) {
                PointSet a = o1.subset(p.members1), b = o2.subset(p.members2);
                Icp.Result fit = icp.register(a, b, p.motion);
                motions[p.id] = fit.transform();
                parts.add(new Part(p.id, p.members1.length, p.members2.length, fit.transform(),
                        fit.symmetricError()));
            }
            joints = joints(detected, motions, o1, o2, options.adjacencyRadius(r));
        }
        int[] input1 = labelled.inputLabels(1, labels1), input2 = labelled.inputLabels(2, labels2);
        if (labelled.isThinned()) {
            parts = Part.recounted(parts, input1, input2);
        }
        timer.end();
        Segmentation s = new Segmentation(NAME, prep.input(1), prep.input(2), input1, input2, parts, joints,
                prep.inputResolution(), scale, timer.millis(),
                refined != null ? refined.result.explained : Double.NaN, refined != null ? refined.result.unlinked : 0)
                .stoppedAtTimeLimit(timer.deadline().reached());
        progress.progress("Done", 1.0);
        return new FeatureResult(s, prep, diagnostics);
    }

    /**
     * The stage of a refinement (GlobalRefinement) and of the motions' last
     * fits. Every discovery run is followed by one; begun after each, it
     * keeps the refinement out of the discovery's last stage in --profile
     * (matching or part detection, whichever the run ended in).
     */
    static final String REFINING = "Refining motions";

    /**
     * The hidden-point charge of the second search and of the final choice
     * between the two searches (GlobalRefinement.HIDDEN steers the first).
     * Where contact hides a stretch of hull in one pose, the true motions
     * leave those points hidden, and at 0.9 a wrong segmentation that carries
     * them onto some other curve is often cheaper: of the 12 benchmark pairs
     * that were wrong, the refined ground truth was cheaper than the result
     * in 4 at 0.9 and in 9 at 0.5. Steering the whole search with the lower
     * charge, though, lets wrong motions explain points as hidden along the
     * way (77 of 90, four animal and star pairs lost). So both searches run,
     * and the one cheaper at this charge is kept: 80 of 90 at 0.5, against
     * 79 at 0.6 and 77 at 0.4 (docs/benchmarks.md); 81 with the last
     * relabelling at this charge ({@link #relabelledAtJudgedCharge}).
     */
    static final double LENIENT_HIDDEN = 0.5;

    /**
     * The chosen segmentation refined once more with a labelling that
     * charges hidden points LENIENT_HIDDEN, as the choice between the
     * searches did; kept when that lowers its energy at this charge. The
     * searches' own labelling charges a hidden point a whole point, so a
     * point that contact hides under its own part's motion goes to any part
     * whose motion carries it near some curve, even a poor fit: a limb's
     * stretch along the body ends up with the body. Only here, with every
     * part and motion already chosen, does the lower charge give it back;
     * during the search it lets wrong motions hide points (docs/benchmarks.md).
     */
    private static Refined relabelledAtJudgedCharge(GlobalRefinement g, PointSet o1, Refined found) {
        GlobalRefinement judge = g.withHiddenCharge(LENIENT_HIDDEN).withChargedLabels();
        Refined again = refine(judge, o1, found.result.motions, found.links, found.jointPositions(),
                found.result.labels1, found.result.labels2);
        return again.result.energyAt(LENIENT_HIDDEN) < found.result.energyAt(LENIENT_HIDDEN) ? again : found;
    }

    /**
     * The search from the first run's detection, and where a part that no
     * joint links to the rest is left, the whole search from pose 2 too.
     */
    private static Refined bothWays(GlobalRefinement g, PointSet o1, PointSet o2, Descriptors d1, Descriptors d2,
            List<DetectedPart> detected, int[] labels1, int[] labels2, SegmentationOptions options, double r,
            double scale, double tau, StageTimer timer, IterativeSegmentation.Shared shared) {
        Refined refined = searched(g, o1, o2, d1, d2, detected, labels1, labels2, options, r, scale, tau, timer,
                shared);
        // A part that no joint links to the rest is most often a limb attached in the wrong place:
        // the discovery grows its clusters in pose 1, and where limbs overlap there, one cluster
        // holds several of them, while pose 2 may show them apart. So such a result is weighed
        // against the whole search run from pose 2 to pose 1.
        if (refined.result.unlinked > 0 && !timer.outOfTime()) {
            Refined other = reversed(g, o1, o2, d1, d2, options, r, scale, timer);
            if (other != null && other.result.energy < refined.result.energy) {
                refined = other;
            }
        }
        return refined;
    }

    /**
     * The search from the first run's detection to a finished segmentation:
     * the runners-up, the reseeding, the fusion, the last stages, and for an
     * unreliable result the first run finished too and the second search by
     * contact place.
     */
    private static Refined searched(GlobalRefinement g, PointSet o1, PointSet o2, Descriptors d1, Descriptors d2,
            List<DetectedPart> detected, int[] labels1, int[] labels2, SegmentationOptions options, double r,
            double scale, double tau, StageTimer timer, IterativeSegmentation.Shared shared) {
        Refined refined;
        refined = refine(g, o1, detected, labels1, labels2);
        refined = dropUnhinged(o1, refined, options, r, scale);
        // every segmentation the search makes, for the fusion
        List<Refined> pool = new ArrayList<>();
        pool.add(refined);
        // Several first parts: the discovery hangs on its first part, so start again from
        // RANSAC's runners-up and keep the segmentation that explains the points best.
        for (Refined other : alternatives(g, o1, o2, d1, d2, options, r, scale, timer, shared)) {
            if (other == null) {
                break; // RANSAC had no more runners-up
            }
            pool.add(other);
            if (other.result.energy < refined.result.energy) {
                refined = other;
            }
        }
        timer.begin("Reseeding", 0.9);
        refined = reseeded(o1, o2, d1, d2, refined, options, r, scale, timer, shared, pool, false);
        timer.begin("Fusing", 0.92);
        refined = fused(o1, refined, pool, options, r, timer);
        Refined first = pool.get(0), fusedBest = refined;
        refined = finished(o1, o2, d1, d2, refined, options, r, scale, tau, timer, shared);
        // The energy before the last stages foretells the energy after them poorly: a first
        // part that took several limbs at once comes out right once the limb splits have cut
        // it up. So an unreliable result is weighed against the first run's, finished too.
        if (first != fusedBest && !reliable(refined) && !timer.outOfTime()) {
            Refined other = finished(o1, o2, d1, d2, first, options, r, scale, tau, timer, shared);
            if (other.result.energy < refined.result.energy) {
                refined = other;
            }
        }
        // A cluster that holds several limbs touches its parent at each of their joints, and
        // the mean of its contacts lies at none of them. So an unreliable result is weighed
        // against a second search that links each contact place on its own.
        if (!reliable(refined) && !timer.outOfTime()) {
            Refined other = bySite(g, o1, o2, d1, d2, pool, options, r, scale, tau, timer, shared);
            if (other.result.energy < refined.result.energy) {
                refined = other;
            }
        }
        return refined;
    }

    /**
     * The whole search with the poses exchanged, its result put back into
     * this pair's terms (labels exchanged, motions inverted, joints at their
     * pose-2 places) and refined by {@code g}, so that its energy compares
     * with the forward search's; null when it detects nothing.
     */
    private static Refined reversed(GlobalRefinement g, PointSet o1, PointSet o2, Descriptors d1, Descriptors d2,
            SegmentationOptions options, double r, double scale, StageTimer timer) {
        timer.begin("Search from pose 2", 0.95);
        IterativeSegmentation.Shared shared = new IterativeSegmentation.Shared();
        IterativeSegmentation seg = new IterativeSegmentation(o2, o1, d2, d1, options, r, scale,
                new FeatureDiagnostics(), timer, 0, shared);
        List<DetectedPart> detected = seg.run();
        timer.begin(REFINING, 0.0); // the refinement below is not the discovery's last stage
        if (detected.isEmpty()) {
            return null;
        }
        GlobalRefinement back = refinement(o2, o1, options, r).withHiddenCharge(g.hiddenCharge());
        double tau = back.tau();
        Refined found = searched(back, o2, o1, d2, d1, detected, seg.labels(1), seg.labels(2), options, r, scale,
                tau, timer, shared);
        RigidTransform[] motions = new RigidTransform[found.result.motions.length];
        for (int k = 1; k < motions.length; k++) {
            motions[k] = found.result.motions[k].inverse();
        }
        List<double[]> at = new ArrayList<>();
        for (Joint j : found.joints) {
            at.add(new double[] {j.x2(), j.y2()});
        }
        return refine(g, o1, motions, found.links, at, found.result.labels2, found.result.labels1);
    }

    private static final class Refined {
        /** The refinement that made it; every segmentation of the pair shares one. */
        final GlobalRefinement refinement;
        final GlobalRefinement.Result result;
        final List<Joint> joints;
        /** For each joint, {parent, child} among the result's labels. */
        final List<int[]> links;

        Refined(GlobalRefinement refinement, GlobalRefinement.Result result, List<Joint> joints, List<int[]> links) {
            this.refinement = refinement;
            this.result = result;
            this.joints = joints;
            this.links = links;
        }

        /** Each joint's position, {x1, y1, x2, y2}, in the order of {@link #links}: a new list. */
        List<double[]> jointPositions() {
            List<double[]> at = new ArrayList<>();
            for (Joint j : joints) {
                at.add(new double[] {j.x1(), j.y1(), j.x2(), j.y2()});
            }
            return at;
        }
    }

    /**
     * Global refinement of the detected parts by {@code g}. Joints of the
     * detection follow their parts through merges and are placed again with
     * the refined motions.
     */
    private static Refined refine(GlobalRefinement g, PointSet o1, List<DetectedPart> detected, int[] labels1,
            int[] labels2) {
        List<int[]> links = new ArrayList<>();
        List<double[]> at = new ArrayList<>();
        for (DetectedPart p : detected) {
            if (p.parent > 0) {
                links.add(new int[] {p.parent, p.id});
                at.add(p.joint);
            }
        }
        return refine(g, o1, motions(detected), links, at, labels1, labels2);
    }

    /**
     * @param links {parent, child} for each joint among the labels of {@code start}
     * @param at the joint estimates of the links, {x1, y1, ...} in pose 1
     */
    private static Refined refine(GlobalRefinement g, PointSet o1, RigidTransform[] start, List<int[]> links,
            List<double[]> at, int[] labels1, int[] labels2) {
        GlobalRefinement.Result res = g.refine(labels1, labels2, start);
        List<int[]> mapped = new ArrayList<>();
        List<double[]> mappedAt = new ArrayList<>();
        for (int k = 0; k < links.size(); k++) {
            mapped.add(new int[] {res.mapping[links.get(k)[0]], res.mapping[links.get(k)[1]]});
            mappedAt.add(at.get(k));
        }
        return withJoints(g, o1, res, mapped, mappedAt);
    }

    /**
     * The refined segmentation with a joint for each link ({parent, child}
     * among its labels) that joins two different live parts, once per pair:
     * placed where both motions agree near the estimate {@code at} (x1, y1 in
     * pose 1), else at the estimate.
     */
    private static Refined withJoints(GlobalRefinement g, PointSet o1, GlobalRefinement.Result res, List<int[]> links,
            List<double[]> at) {
        List<Joint> joints = new ArrayList<>();
        List<int[]> kept = new ArrayList<>();
        java.util.Set<Long> seen = new java.util.HashSet<>();
        for (int k = 0; k < links.size(); k++) {
            int parent = links.get(k)[0], child = links.get(k)[1];
            if (parent == 0 || child == 0 || parent == child || !seen.add(pairKey(parent, child))) {
                continue;
            }
            double[] est = at.get(k);
            double reachOfChild = PreparedPair.gyration(o1.subset(IntList.indicesOf(res.labels1, child)));
            double[] pivot = JointEstimator.pivot(res.motions[parent], res.motions[child],
                    new double[] {est[0], est[1]}, reachOfChild);
            double px = pivot != null ? pivot[0] : est[0], py = pivot != null ? pivot[1] : est[1];
            joints.add(new Joint(joints.size() + 1, parent, child, px, py, res.motions[child].applyX(px, py),
                    res.motions[child].applyY(px, py)));
            kept.add(new int[] {parent, child});
        }
        return new Refined(g, res, joints, kept);
    }

    /**
     * The global refinement of the pair at residual threshold tau, with the
     * pipeline's settings. It holds what depends on the points alone (curves,
     * hull neighbours, opposite points, silhouettes), so one serves every
     * segmentation of the pair, side by side too: it is never changed.
     */
    private static GlobalRefinement refinement(PointSet o1, PointSet o2, SegmentationOptions options, double r) {
        int min1 = options.minPartPoints(o1.size()), min2 = options.minPartPoints(o2.size());
        // the curves tau is measured on are the refinement's own: made once
        CurveDistance c1 = new CurveDistance(o1, CurveDistance.REACH_SPACINGS * r), c2 = new CurveDistance(o2, CurveDistance.REACH_SPACINGS * r);
        return new GlobalRefinement(c1, c2, residualThreshold(c1, c2), options.growRadius(r), SMOOTHING,
                MERGE_SHARE * Math.min(min1, min2), min1, min2, LINK_SHARE * PreparedPair.gyration(o1));
    }

    /**
     * The segmentation with its links completed by contact (see
     * ContactTree): the links it has stay, and every set of parts they
     * leave apart gets a joint to a part it touches. A fused segmentation
     * comes from no single discovery and has none to start from; a
     * discovery leaves parts found by a RANSAC restart unlinked.
     */
    private static Refined linkedByContact(PointSet o1, Refined found, double adjacency) {
        List<int[]> links = new ArrayList<>(found.links);
        List<double[]> at = found.jointPositions();
        ContactTree.complete(o1, found.result, adjacency, links, at);
        return withJoints(found.refinement, o1, found.result, links, at);
    }

    private static Refined linkedByContact(GlobalRefinement g, PointSet o1, GlobalRefinement.Result res,
            double adjacency) {
        return linkedByContact(o1, new Refined(g, res, new ArrayList<>(), new ArrayList<>()), adjacency);
    }

    /**
     * The segmentations from RANSAC's runners-up, in their order; null from
     * the first runner-up RANSAC did not have. They read only what the first
     * run left in {@code shared}, so with more than one thread they run side
     * by side, each with its own timer, and give the same results.
     */
    private static Refined[] alternatives(GlobalRefinement g, PointSet o1, PointSet o2, Descriptors d1,
            Descriptors d2, SegmentationOptions options, double r, double scale, StageTimer timer,
            IterativeSegmentation.Shared shared) {
        int n = LrpRansac.ALTERNATIVES;
        Refined[] out = new Refined[n];
        int threads = Math.min(n, options.threads());
        if (threads <= 1) {
            for (int v = 1; v <= n; v++) {
                out[v - 1] = alternative(g, o1, o2, d1, d2, options, r, scale, timer, shared, v);
                // null too once the time is up: no later runner-up runs then
                if (out[v - 1] == null) {
                    break;
                }
            }
            return out;
        }
        // the wall time of the runs side by side; their own stage times would add up to more
        timer.begin("Runners-up, " + threads + " threads", 0.7);
        List<java.util.concurrent.Callable<Refined>> jobs = new ArrayList<>();
        for (int v = 1; v <= n; v++) {
            final int variant = v;
            final StageTimer own = timer.beside();
            jobs.add(() -> alternative(g, o1, o2, d1, d2, options, r, scale, own, shared, variant));
        }
        return Jobs.sideBySide(jobs, threads).toArray(new Refined[0]);
    }

    /**
     * The search again with each place where a cluster touches a part linked
     * on its own (see ContactJoint#sites): the first run and the runners-up,
     * then reseeding from the best of them, both ways, and the fusion of
     * everything found so far ({@code pool} too), finished. Two ways of
     * linking give more segmentations to choose from, and the finished
     * energies judge between them.
     */
    private static Refined bySite(GlobalRefinement g, PointSet o1, PointSet o2, Descriptors d1, Descriptors d2,
            List<Refined> pool, SegmentationOptions options, double r, double scale, double tau, StageTimer timer,
            IterativeSegmentation.Shared shared) {
        timer.begin("Search by contact place", 0.93);
        List<java.util.concurrent.Callable<Refined>> jobs = new ArrayList<>();
        int threads = Math.min(LrpRansac.ALTERNATIVES + 1, options.threads());
        for (int v = 0; v <= LrpRansac.ALTERNATIVES; v++) {
            final int variant = v;
            final StageTimer own = threads > 1 ? timer.beside() : timer;
            jobs.add(() -> {
                if (variant > 0 && own.outOfTime()) {
                    return null; // as when RANSAC has no more runners-up
                }
                IterativeSegmentation run = new IterativeSegmentation(o1, o2, d1, d2, options, r, scale,
                        new FeatureDiagnostics(), own, variant, shared).withContactSites();
                List<DetectedPart> found = run.run();
                own.begin(REFINING, 0.0);
                if (variant > 0 && !run.variantFound()) {
                    return null;
                }
                return dropUnhinged(o1, refine(g, o1, found, run.labels(1), run.labels(2)), options, r, scale);
            });
        }
        List<Refined> all = new ArrayList<>(pool);
        Refined best = null;
        for (Refined run : threads > 1 ? Jobs.sideBySide(jobs, threads) : Jobs.inOrder(jobs)) {
            if (run == null) {
                break; // RANSAC had no more runners-up
            }
            all.add(run);
            if (best == null || run.result.energy < best.result.energy) {
                best = run;
            }
        }
        best = reseeded(o1, o2, d1, d2, best, options, r, scale, timer, shared, all, true);
        return finished(o1, o2, d1, d2, fused(o1, best, all, options, r, timer), options, r, scale, tau, timer,
                shared);
    }

    private static Refined alternative(GlobalRefinement g, PointSet o1, PointSet o2, Descriptors d1,
            Descriptors d2, SegmentationOptions options, double r, double scale, StageTimer timer,
            IterativeSegmentation.Shared shared, int variant) {
        if (timer.outOfTime()) {
            return null;
        }
        IterativeSegmentation alt = new IterativeSegmentation(o1, o2, d1, d2, options, r, scale,
                new FeatureDiagnostics(), timer, variant, shared);
        List<DetectedPart> found = alt.run();
        timer.begin(REFINING, 0.0);
        if (!alt.variantFound()) {
            return null;
        }
        Refined other = refine(g, o1, found, alt.labels(1), alt.labels(2));
        return dropUnhinged(o1, other, options, r, scale);
    }

    /**
     * The discovery again from each part of the best segmentation as its
     * first part, in place of RANSAC's: a wrong first part misleads all the
     * joint rotations after it, while a right part found later, a limb say,
     * leads them from a different start. A run that ends at a lower energy
     * replaces the best, and its parts seed the next round. Only an
     * unreliable result (see Segmentation#reliable: too little explained, or
     * parts that no joint links to the rest) is searched again: that is where
     * the search most often went wrong, and a reliable result costs nothing
     * more. Every run's segmentation is added to {@code pool}. With
     * {@code bothWays} each part seeds two runs, one linking the mean contact
     * of each cluster and one each contact place (see bySite).
     */
    private static Refined reseeded(PointSet o1, PointSet o2, Descriptors d1, Descriptors d2, Refined found,
            SegmentationOptions options, double r, double scale, StageTimer timer,
            IterativeSegmentation.Shared shared, List<Refined> pool, boolean bothWays) {
        Refined best = found;
        int min1 = options.minPartPoints(o1.size()), min2 = options.minPartPoints(o2.size());
        int threads = options.threads();
        for (int round = 0; round < RESEED_ROUNDS && !reliable(best) && !timer.outOfTime(); round++) {
            Refined start = best;
            List<java.util.concurrent.Callable<Refined>> jobs = new ArrayList<>();
            for (int k = 1; k <= start.result.partCount(); k++) {
                int[] m1 = IntList.indicesOf(start.result.labels1, k), m2 = IntList.indicesOf(start.result.labels2, k);
                if (m1.length < min1 || m2.length < min2) {
                    continue;
                }
                RigidTransform motion = start.result.motions[k];
                for (int mode = 0; mode <= (bothWays ? 1 : 0); mode++) {
                    StageTimer own = threads > 1 ? timer.beside() : timer;
                    boolean bySite = mode == 1;
                    jobs.add(() -> {
                        if (own.outOfTime()) {
                            return null;
                        }
                        IterativeSegmentation run = new IterativeSegmentation(o1, o2, d1, d2, options, r, scale,
                                new FeatureDiagnostics(), own, 0, shared).seededWith(m1, m2, motion);
                        if (bySite) {
                            run.withContactSites();
                        }
                        List<DetectedPart> parts = run.run();
                        own.begin(REFINING, 0.0);
                        return dropUnhinged(o1, refine(start.refinement, o1, parts, run.labels(1), run.labels(2)),
                                options, r, scale);
                    });
                }
            }
            // runs that only read what the first run left: side by side they give the same result
            for (Refined other : threads > 1 ? Jobs.sideBySide(jobs, threads) : Jobs.inOrder(jobs)) {
                if (other == null) {
                    continue; // left out at the time limit
                }
                pool.add(other);
                if (other.result.energy < best.result.energy) {
                    best = other;
                }
            }
            if (best == start) {
                break;
            }
        }
        return best;
    }

    /**
     * Every segmentation the search made, fused one at a time into the best
     * (see GlobalRefinement#fuse), the lowest energy first; a fusion stays
     * when it lowers the energy. Each run of the discovery may have found
     * different parts right, a limb here and its twin there, and the best run
     * alone keeps the mistakes of its own. Fused segmentations come from no
     * single discovery, so their joints are linked by contact.
     */
    private static Refined fused(PointSet o1, Refined best, List<Refined> pool, SegmentationOptions options,
            double r, StageTimer timer) {
        GlobalRefinement g = best.refinement;
        List<Refined> order = new ArrayList<>(pool);
        order.sort((x, y) -> Double.compare(x.result.energy, y.result.energy));
        Refined fused = best;
        for (Refined other : order) {
            if (timer.outOfTime()) {
                break;
            }
            if (other == fused) {
                continue;
            }
            // the joints by contact leave the energy as it is: only a fusion that wins needs them
            GlobalRefinement.Result candidate = g.fuse(fused.result, other.result);
            if (candidate.energy < fused.result.energy) {
                fused = linkedByContact(g, o1, candidate, 2 * options.growRadius(r));
            }
        }
        return fused;
    }

    /** The last stages: parts the discovery missed, limbs hidden in a part, parts that do not pay, parts in pieces. */
    private static Refined finish(PointSet o1, PointSet o2, Descriptors d1, Descriptors d2, Refined found,
            SegmentationOptions options, double r, double scale, double tau, StageTimer timer, LimbSplits limbs) {
        timer.begin("Missed parts", 0.93);
        Refined refined = addMissedParts(o1, o2, d1, d2, found, options, r, scale, tau, timer);
        refined = dropUnhinged(o1, refined, options, r, scale);
        timer.begin("Limb splits", 0.935);
        refined = splitLimbs(o1, refined, options, r, limbs, timer);
        timer.begin("Pruning parts", 0.94);
        refined = pruned(o1, refined);
        timer.begin("Piece splits", 0.945);
        Refined split = splitPieces(o1, o2, refined, options, r, tau, timer);
        if (split == refined) {
            return refined;
        }
        timer.begin("Pruning parts", 0.948);
        return pruned(o1, split);
    }

    /**
     * The last stages, again while they lower the energy: a part found or
     * dropped at the end changes what is unexplained. A pass that changed
     * nothing would change nothing the next time either.
     */
    private static Refined finished(PointSet o1, PointSet o2, Descriptors d1, Descriptors d2, Refined found,
            SegmentationOptions options, double r, double scale, double tau, StageTimer timer,
            IterativeSegmentation.Shared shared) {
        Refined refined = found;
        LimbSplits limbs = shared.limbSplits(() -> limbSplits(o1, o2, options, r, tau));
        for (int pass = 0; pass < FINISH_PASSES && (pass == 0 || !timer.outOfTime()); pass++) {
            Refined again = finish(o1, o2, d1, d2, refined, options, r, scale, tau, timer, limbs);
            if (again == refined || (pass > 0 && !(again.result.energy < refined.result.energy))) {
                break;
            }
            refined = again;
        }
        return refined;
    }

    /** Whether the result passes both checks of Segmentation#reliable. */
    private static boolean reliable(Refined found) {
        return found.result.explained >= Segmentation.RELIABLE_SHARE && found.result.unlinked == 0;
    }

    /** The segmentation without the parts whose dropping lowers the energy (see PartPruning). */
    private static Refined pruned(PointSet o1, Refined found) {
        return PartPruning.pruned(found, f -> f.result.labels1, f -> f.result.partCount(),
                f -> f.result.energy, (f, drop) -> without(o1, f, drop));
    }

    /**
     * Passes of the last stages at most, each kept while it lowers the
     * energy. On the benchmark (docs/benchmarks.md) 3 passes put one more
     * pair right than one pass (66 against 65 of 90), none fewer; before the
     * energy counted unlinked parts, the same repetition lost cases.
     */
    static final int FINISH_PASSES = 3;

    /** Rounds of reseeding at most; each tries every part of the best segmentation so far. */
    static final int RESEED_ROUNDS = 4;

    /** Rounds of missed-part proposals at most, and pieces tried per round. */
    static final int MISSED_ROUNDS = 4;
    static final int MISSED_PIECES = 3;

    /**
     * Proposals for parts the discovery missed (see MissedParts): each
     * unexplained piece of hull, largest first, gets the patch hypothesis
     * that explains most of it as a new part; the refinement then decides,
     * and the proposal stays only when it lowers the energy. A kept part is
     * linked by a joint to the part it touches most.
     */
    private static Refined addMissedParts(PointSet o1, PointSet o2, Descriptors d1, Descriptors d2, Refined found,
            SegmentationOptions options, double r, double scale, double tau, StageTimer timer) {
        double reach = CurveDistance.REACH_SPACINGS * r, grow = options.growRadius(r);
        MissedParts missed = new MissedParts(o1, o2, d1.normals, d2.normals, tau, grow,
                2 * options.featureRadius(r, scale), Math.max(r, 3.0), reach, options.minPartPoints(o1.size()));
        Refined best = found;
        for (int round = 0; round < MISSED_ROUNDS && !timer.outOfTime(); round++) {
            boolean better = false;
            GlobalRefinement.Result res = best.result;
            boolean[] free2 = missed.unexplained(2, res.labels1, res.labels2, res.motions);
            List<int[]> pieces = missed.unexplainedPieces(missed.unexplained(1, res.labels1, res.labels2,
                    res.motions));
            for (int p = 0; p < Math.min(MISSED_PIECES, pieces.size()) && !better; p++) {
                MissedParts.Proposal prop = missed.propose(pieces.get(p), free2);
                if (prop == null) {
                    continue;
                }
                Refined candidate = withPart(o1, best, prop.members1, prop.members2, prop.motion, 0, null,
                        2 * options.growRadius(r));
                if (candidate.result.energy < best.result.energy) {
                    best = candidate;
                    better = true;
                }
            }
            if (!better) {
                break;
            }
        }
        return best;
    }

    /**
     * The segmentation with one part more, its points given in both poses,
     * refined. The new part is linked by a joint to {@code parent} at
     * {@code joint} ({x1, y1, x2, y2}); with parent 0, to the part it
     * touches most, at their contact.
     */
    private static Refined withPart(PointSet o1, Refined found, int[] members1, int[] members2,
            RigidTransform motion, int parent, double[] joint, double adjacency) {
        int added = found.result.motions.length;
        int[] l1 = found.result.labels1.clone(), l2 = found.result.labels2.clone();
        for (int i : members1) {
            l1[i] = added;
        }
        for (int j : members2) {
            l2[j] = added;
        }
        RigidTransform[] m = java.util.Arrays.copyOf(found.result.motions, added + 1);
        m[added] = motion;
        List<int[]> links = new ArrayList<>(found.links);
        List<double[]> at = found.jointPositions();
        if (parent > 0) {
            links.add(new int[] {parent, added});
            at.add(joint);
        } else {
            double[] contact = ContactJoint.withNeighbour(o1, l1, members1, added, adjacency);
            if (contact != null) {
                links.add(new int[] {(int) contact[2], added});
                at.add(new double[] {contact[0], contact[1], contact[0], contact[1]});
            }
        }
        return refine(found.refinement, o1, m, links, at, l1, l2);
    }

    /** Rounds of limb splits at most, and proposals tried per round. */
    static final int LIMB_ROUNDS = 4;
    static final int LIMB_PROPOSALS = 3;

    /**
     * Proposals of limbs hidden inside a part (see LimbSplits), best first;
     * one stays when the refined segmentation with it ends at a lower energy,
     * linked by a joint at its pivot to the part it came out of.
     */
    private static LimbSplits limbSplits(PointSet o1, PointSet o2, SegmentationOptions options, double r,
            double tau) {
        return new LimbSplits(o1, o2, tau, CurveDistance.REACH_SPACINGS * r, options.minPartPoints(o1.size()),
                options.minPartPoints(o2.size()));
    }

    private static Refined splitLimbs(PointSet o1, Refined found, SegmentationOptions options, double r,
            LimbSplits splits, StageTimer timer) {
        double adjacency = 2 * options.growRadius(r);
        return inRounds(found, LIMB_ROUNDS, LIMB_PROPOSALS, timer,
                best -> splits.propose(best.result.labels1, best.result.labels2, best.result.motions),
                (best, prop) -> withPart(o1, best, prop.members1, prop.members2, prop.motion, prop.parent,
                        new double[] {prop.pivotX, prop.pivotY, prop.motion.applyX(prop.pivotX, prop.pivotY),
                                prop.motion.applyY(prop.pivotX, prop.pivotY)}, adjacency));
    }

    /**
     * Proposals kept by the energy, in rounds at most: each round offers the
     * first {@code perRound} proposals for the best segmentation so far, in
     * their order, and keeps the first whose refined segmentation ends at a
     * lower energy; a round that keeps none ends them, and so does the time limit.
     */
    private static <P> Refined inRounds(Refined found, int rounds, int perRound, StageTimer timer,
            java.util.function.Function<Refined, List<P>> propose,
            java.util.function.BiFunction<Refined, P, Refined> withProposal) {
        Refined best = found;
        for (int round = 0; round < rounds && !timer.outOfTime(); round++) {
            List<P> props = propose.apply(best);
            Refined better = null;
            for (int p = 0; p < Math.min(perRound, props.size()) && better == null; p++) {
                Refined candidate = withProposal.apply(best, props.get(p));
                if (candidate.result.energy < best.result.energy) {
                    better = candidate;
                }
            }
            if (better == null) {
                break;
            }
            best = better;
        }
        return best;
    }

    /** Rounds of piece splits at most, and proposals tried per round. */
    static final int PIECE_ROUNDS = 4;
    static final int PIECE_PROPOSALS = 1;

    /**
     * Proposals to split a part whose pose-1 points lie in pieces apart (see
     * PieceSplits), largest gain first; one stays when the refined
     * segmentation with it ends at a lower energy. The largest piece keeps
     * the part's label; the others become parts linked by contact.
     */
    private static Refined splitPieces(PointSet o1, PointSet o2, Refined found, SegmentationOptions options,
            double r, double tau, StageTimer timer) {
        double adjacency = 2 * options.growRadius(r);
        PieceSplits splits = new PieceSplits(o1, o2, tau, CurveDistance.REACH_SPACINGS * r, adjacency, options.minPartPoints(o1.size()),
                new Icp(options.icpIterations(), options.matchTrim()));
        return inRounds(found, PIECE_ROUNDS, PIECE_PROPOSALS, timer,
                best -> splits.propose(best.result.labels1, best.result.labels2, best.result.motions),
                (best, prop) -> withPieces(o1, best, prop, adjacency));
    }

    /** The segmentation with a part split into its pieces, refined; the part's pose-2 points are labelled anew. */
    private static Refined withPieces(PointSet o1, Refined found, PieceSplits.Proposal prop, double adjacency) {
        int k = prop.part, parts = found.result.motions.length - 1, extra = prop.pieces.size() - 1;
        int[] l1 = found.result.labels1.clone(), l2 = found.result.labels2.clone();
        RigidTransform[] m = java.util.Arrays.copyOf(found.result.motions, parts + 1 + extra);
        m[k] = prop.motions.get(0);
        for (int p = 1; p <= extra; p++) {
            m[parts + p] = prop.motions.get(p);
            for (int i : prop.pieces.get(p)) {
                l1[i] = parts + p;
            }
        }
        for (int j = 0; j < l2.length; j++) {
            if (l2[j] == k) {
                l2[j] = 0;
            }
        }
        List<int[]> links = new ArrayList<>(found.links);
        List<double[]> at = found.jointPositions();
        for (int p = 1; p <= extra; p++) {
            double[] contact = ContactJoint.withNeighbour(o1, l1, prop.pieces.get(p), parts + p, adjacency);
            if (contact != null) {
                links.add(new int[] {(int) contact[2], parts + p});
                at.add(new double[] {contact[0], contact[1], contact[0], contact[1]});
            }
        }
        return refine(found.refinement, o1, m, links, at, l1, l2);
    }

    /**
     * Drops the small parts that hang on no neighbour by a joint (see
     * Hinges) with their motions, and refines again: their points go to the
     * parts that explain them best.
     */
    private static Refined dropUnhinged(PointSet o1, Refined found, SegmentationOptions options, double r,
            double scale) {
        GlobalRefinement.Result res = found.result;
        boolean[] drop = Hinges.unhinged(o1, res.labels1, res.motions, 2 * options.featureRadius(r, scale),
                2 * options.growRadius(r), HINGE_SHARE);
        boolean any = false;
        for (boolean d : drop) {
            any |= d;
        }
        return any ? without(o1, found, drop) : found;
    }

    /** The segmentation without the flagged parts and their motions, refined again. */
    private static Refined without(PointSet o1, Refined found, boolean[] drop) {
        GlobalRefinement.Result res = found.result;
        int parts = res.motions.length - 1;
        // the kept parts, renumbered; the dropped ones' motions go too, so no point returns to them
        int[] renumber = new int[parts + 1];
        List<RigidTransform> kept = new ArrayList<>();
        kept.add(null);
        for (int k = 1; k <= parts; k++) {
            if (!drop[k]) {
                kept.add(res.motions[k]);
                renumber[k] = kept.size() - 1;
            }
        }
        int[] l1 = new int[res.labels1.length], l2 = new int[res.labels2.length];
        for (int i = 0; i < l1.length; i++) {
            l1[i] = renumber[res.labels1[i]];
        }
        for (int j = 0; j < l2.length; j++) {
            l2[j] = renumber[res.labels2[j]];
        }
        List<int[]> links = new ArrayList<>();
        List<double[]> at = new ArrayList<>(), positions = found.jointPositions();
        for (int k = 0; k < found.links.size(); k++) {
            int a = renumber[found.links.get(k)[0]], b = renumber[found.links.get(k)[1]];
            if (a > 0 && b > 0) {
                links.add(new int[] {a, b});
                at.add(positions.get(k));
            }
        }
        return refine(found.refinement, o1, kept.toArray(new RigidTransform[0]), links, at, l1, l2);
    }

    /** Only parts with fewer pose-1 points than this share of the median part are tested for a hinge. */
    static final double HINGE_SHARE = 1.0;

    /**
     * The refinement once more, on every cleaned point: the working points'
     * labels spread to their neighbours, and the motions and joints found on
     * the working points as the start. Motions and labels near the joints
     * then have the input's own precision.
     */
    private static Refined polish(PreparedPair working, PreparedPair target, Refined found,
            SegmentationOptions options) {
        PointSet f1 = target.object(1), f2 = target.object(2);
        int[] l1 = PreparedPair.carry(working.object(1), found.result.labels1, f1, working.resolution());
        int[] l2 = PreparedPair.carry(working.object(2), found.result.labels2, f2, working.resolution());
        List<double[]> at = found.jointPositions();
        double r = target.resolution();
        return refine(refinement(f1, f2, options, r), f1, found.result.motions, found.links, at, l1, l2);
    }

    /**
     * The polish runs on every point up to this many working sets, and on a
     * set thinned to that size above: the refinement costs about the points
     * times the parts, so a 200,000-point hull is polished at 4,000 points
     * and labelled from them.
     */
    static final int POLISH_FACTOR = 4;

    private static RigidTransform[] motions(List<DetectedPart> detected) {
        RigidTransform[] m = new RigidTransform[detected.size() + 1];
        for (DetectedPart p : detected) {
            m[p.id] = p.motion;
        }
        return m;
    }

    /**
     * The residual at which a point counts as unexplained, from the data's own
     * noise: a multiple of the hulls' roughness (see CurveDistance#roughness),
     * at least a pixel. It does not depend on any detection, so segmentations
     * from different first parts are judged alike.
     */
    static double residualThreshold(CurveDistance c1, CurveDistance c2) {
        double rough = Math.max(c1.roughness(), c2.roughness());
        return Math.max(1.0, Confidence.ROUGHNESS_FACTOR * rough);
    }

    /** Pieces of a part farther apart than this share of the object's radius of gyration are split. */
    static final double LINK_SHARE = 0.5;
    /** Weight of the smoothing term against one point's cost. */
    static final double SMOOTHING = 0.5;
    /**
     * The price of a part, as a share of the fewest points a part may have:
     * a part stays apart from its neighbour, and in the energy, only when it
     * explains that many points more than the segmentation without it.
     */
    static final double MERGE_SHARE = 1.0;

    private static long pairKey(int a, int b) {
        return Math.min(a, b) * 100000L + Math.max(a, b);
    }

    private static int count(int[] labels, int k) {
        int c = 0;
        for (int l : labels) {
            c += l == k ? 1 : 0;
        }
        return c;
    }


    /**
     * Only the first stages: the reciprocal feature matches between the two
     * cleaned poses, as object-point indices of {@code prepared}. For studies of
     * the descriptors and distances (thesis 4.4.1).
     */
    public static Correspondences matches(PreparedPair prepared, SegmentationOptions options) {
        StageTimer timer = new StageTimer(ProgressListener.NONE);
        double r = prepared.resolution(), scale = prepared.scale();
        Descriptors d1 = Descriptors.compute(prepared.object(1), options, r, scale, timer, 0);
        Descriptors d2 = Descriptors.compute(prepared.object(2), options, r, scale, timer, 0);
        HistogramDistance distance = HistogramDistance.parse(options.histogramDistance());
        int[] c1 = IntList.range(prepared.object(1).size()), c2 = IntList.range(prepared.object(2).size());
        if (options.uniqueHistograms()) {
            c1 = FeatureMatcher.unique(d1.histograms, c1, d1.bins, distance);
            c2 = FeatureMatcher.unique(d2.histograms, c2, d2.bins, distance);
        }
        return FeatureMatcher.reciprocal(d1.histograms, c1, d2.histograms, c2, d1.bins, distance);
    }

    /**
     * A joint for every part found through another (thesis 4.2.6), placed
     * where both final motions agree when the parts turned against each other
     * (as in the linear pipeline, thesis 3.4), else at the detection's
     * estimate. Parts found by a RANSAC restart get joints to the parts they
     * touch in both poses.
     */
    private static List<Joint> joints(List<DetectedPart> detected, RigidTransform[] motions, PointSet o1,
            PointSet o2, double adjacency) {
        List<Joint> out = new ArrayList<>();
        for (DetectedPart p : detected) {
            if (p.parent > 0) {
                out.add(place(out.size() + 1, p.parent, p.id, p.joint, motions, o1, p));
            }
        }
        for (DetectedPart p : detected) {
            if (p.parent != 0 || p.id == 1) {
                continue;
            }
            for (DetectedPart q : detected) {
                if (q.id == p.id || (q.parent == 0 && q.id > p.id)) {
                    continue;
                }
                double[] c1 = touch(o1, p.members1, q.members1, adjacency);
                double[] c2 = touch(o2, p.members2, q.members2, adjacency);
                if (c1 != null && c2 != null) {
                    out.add(place(out.size() + 1, q.id, p.id, new double[] {c1[0], c1[1], c2[0], c2[1]}, motions, o1,
                            p));
                }
            }
        }
        return out;
    }

    private static Joint place(int id, int parent, int child, double[] est, RigidTransform[] motions, PointSet o1,
            DetectedPart childPart) {
        double reach = PreparedPair.gyration(o1.subset(childPart.members1));
        double[] pivot = JointEstimator.pivot(motions[parent], motions[child], new double[] {est[0], est[1]}, reach);
        if (pivot != null) {
            return new Joint(id, parent, child, pivot[0], pivot[1], motions[child].applyX(pivot[0], pivot[1]),
                    motions[child].applyY(pivot[0], pivot[1]));
        }
        return new Joint(id, parent, child, est[0], est[1], est[2], est[3]);
    }

    private static double[] touch(PointSet o, int[] a, int[] b, double radius) {
        PointSet pb = o.subset(b);
        return ContactJoint.estimate(o.subset(a), pb, new GridIndex(pb, Math.max(1.0, radius)), radius);
    }
}
