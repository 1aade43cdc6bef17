package org.rigidparts.feature;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import org.rigidparts.core.IntList;
import org.rigidparts.core.Neighbourhoods;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Procrustes;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.core.StageTimer;
import org.rigidparts.select.MotionProposer;

/**
 * Motions proposed from the thesis's feature stages: normals and FPFH of
 * both poses (thesis 4.1), reciprocal matching (4.2.1) and RANSAC on samples
 * of two correspondences (4.2.5). Unlike the thesis's RANSAC, which keeps the
 * one motion of the largest part, this keeps many: each sample pairs two
 * correspondences that lie close together in pose 1, so that both likely
 * fall on one part, and every motion whose inlier correspondences are not
 * mostly another's is handed on, together with the patch alignments of
 * PatchAlignment, which need no descriptor. Points left unexplained are matched again
 * among themselves, where reciprocity finds matches that the whole object's
 * similar shapes hid.
 */
public final class FeatureProposals implements MotionProposer {
    /** Two-correspondence samples drawn per call, at most. */
    static final int SAMPLES = 2000;
    /** Motions handed on per call, at most. */
    static final int KEPT = 32;
    /** A motion sharing more than this share of its inliers with a better one adds nothing. */
    static final double SHARED = 0.5;
    /** Correspondences a sample's partner is drawn from: the nearest in pose 1. */
    static final int PARTNERS = 24;

    private final PointSet o1;
    private final PointSet o2;
    private final Descriptors d1;
    private final Descriptors d2;
    private final HistogramDistance distance;
    private final double inlierDistance;
    private final double minBaseline;
    private final double sampleReach;
    private final Random rng;
    private final PatchAlignment patches;
    private final double growRadius;

    public FeatureProposals(PointSet o1, PointSet o2, SegmentationOptions options, double r, double scale,
            StageTimer timer) {
        this.o1 = o1;
        this.o2 = o2;
        this.d1 = Descriptors.compute(o1, options, r, scale, timer, 0.05);
        this.d2 = Descriptors.compute(o2, options, r, scale, timer, 0.15);
        this.distance = HistogramDistance.parse(options.histogramDistance());
        // as the thesis's RANSAC: a moved point overlaps within tau RANSAC; a match may sit one
        // such distance off along the curve at either end
        this.inlierDistance = 2 * options.ransacOverlap(r);
        double feature = options.featureRadius(r, scale);
        this.minBaseline = feature;
        this.sampleReach = 3 * feature;
        this.rng = new Random(options.seed());
        // as the feature pipeline's patch hypotheses: patches of two limb widths
        // but all of every seed's best, not the pipeline's 48: the cap lost small parts' motions
        // (docs/energy.md: true parts with a proposal within r, 46 % with the cap and 55 % without)
        this.patches = new PatchAlignment(2 * feature, options.ransacOverlap(r), Math.max(r, 3.0),
                PatchAlignment.EVERY_SEED);
        this.growRadius = options.growRadius(r);
    }

    @Override
    public List<RigidTransform> initial() {
        return proposals(IntList.range(o1.size()), IntList.range(o2.size()));
    }

    /** RANSAC's motions and the patch alignments, for some points of each pose. */
    private List<RigidTransform> proposals(int[] c1, int[] c2) {
        List<RigidTransform> out = ransac(FeatureMatcher.reciprocal(d1.histograms, c1, d2.histograms, c2, d1.bins,
                distance));
        out.addAll(patches.hypotheses(new Subset(o1, c1, growRadius), IterativeSegmentation.tangents(d1.normals, c1),
                new Subset(o2, c2, growRadius), IterativeSegmentation.tangents(d2.normals, c2)));
        return out;
    }

    @Override
    public List<RigidTransform> more(boolean[] unexplained1, boolean[] unexplained2) {
        int[] c1 = flagged(unexplained1), c2 = flagged(unexplained2);
        if (c1.length < 2 || c2.length < 2) {
            return new ArrayList<>();
        }
        return proposals(c1, c2);
    }

    private static int[] flagged(boolean[] f) {
        IntList out = new IntList();
        for (int i = 0; i < f.length; i++) {
            if (f[i]) {
                out.add(i);
            }
        }
        return out.toArray();
    }

    /** Distinct motions from local two-correspondence samples, most inliers first. */
    List<RigidTransform> ransac(Correspondences cs) {
        int m = cs.size();
        List<RigidTransform> out = new ArrayList<>();
        if (m < 2) {
            return out;
        }
        double[] sx = new double[m], sy = new double[m];
        for (int k = 0; k < m; k++) {
            sx[k] = o1.x(cs.source(k));
            sy[k] = o1.y(cs.source(k));
        }
        Neighbourhoods near = Neighbourhoods.build(new PointSet(sx, sy), PARTNERS, sampleReach);
        List<RigidTransform> motions = new ArrayList<>();
        List<boolean[]> inlierSets = new ArrayList<>();
        List<Integer> scores = new ArrayList<>();
        int samples = (int) Math.min(SAMPLES, 4L * m * PARTNERS);
        int[] pair = new int[2], target = new int[2];
        for (int s = 0; s < samples; s++) {
            int a = rng.nextInt(m);
            if (near.count(a) == 0) {
                continue;
            }
            int b = near.neighbour(a, rng.nextInt(near.count(a)));
            double ds = Math.hypot(sx[a] - sx[b], sy[a] - sy[b]);
            int ta = cs.target(a), tb = cs.target(b);
            double dd = Math.hypot(o2.x(ta) - o2.x(tb), o2.y(ta) - o2.y(tb));
            if (ds < minBaseline || Math.abs(ds - dd) > 2 * inlierDistance) {
                continue;
            }
            pair[0] = cs.source(a);
            pair[1] = cs.source(b);
            target[0] = ta;
            target[1] = tb;
            RigidTransform t = Procrustes.fit(o1, pair, o2, target);
            boolean[] in = new boolean[m];
            int score = inliers(cs, t, in);
            if (score >= 3) {
                motions.add(t);
                inlierSets.add(in);
                scores.add(score);
            }
        }
        Integer[] order = new Integer[motions.size()];
        for (int k = 0; k < order.length; k++) {
            order[k] = k;
        }
        Arrays.sort(order, (x, y) -> scores.get(x).equals(scores.get(y)) ? Integer.compare(x, y)
                : Integer.compare(scores.get(y), scores.get(x)));
        List<boolean[]> kept = new ArrayList<>();
        for (int k : order) {
            if (out.size() >= KEPT) {
                break;
            }
            boolean[] in = inlierSets.get(k);
            if (mostlyShared(in, scores.get(k), kept)) {
                continue;
            }
            kept.add(in);
            out.add(refined(cs, in, motions.get(k)));
        }
        return out;
    }

    private int inliers(Correspondences cs, RigidTransform t, boolean[] in) {
        double lim = inlierDistance * inlierDistance;
        int n = 0;
        for (int k = 0; k < cs.size(); k++) {
            int i = cs.source(k), j = cs.target(k);
            double dx = t.applyX(o1.x(i), o1.y(i)) - o2.x(j), dy = t.applyY(o1.x(i), o1.y(i)) - o2.y(j);
            if (dx * dx + dy * dy <= lim) {
                in[k] = true;
                n++;
            }
        }
        return n;
    }

    private static boolean mostlyShared(boolean[] in, int size, List<boolean[]> kept) {
        for (boolean[] other : kept) {
            int shared = 0;
            for (int k = 0; k < in.length; k++) {
                if (in[k] && other[k]) {
                    shared++;
                }
            }
            if (shared > SHARED * size) {
                return true;
            }
        }
        return false;
    }

    /** Procrustes on all of a motion's inlier correspondences. */
    private RigidTransform refined(Correspondences cs, boolean[] in, RigidTransform t) {
        IntList a = new IntList(), b = new IntList();
        for (int k = 0; k < in.length; k++) {
            if (in[k]) {
                a.add(cs.source(k));
                b.add(cs.target(k));
            }
        }
        return a.size() >= 3 ? Procrustes.fit(o1, a.toArray(), o2, b.toArray()) : t;
    }
}
