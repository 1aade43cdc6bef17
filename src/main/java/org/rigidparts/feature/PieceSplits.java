package org.rigidparts.feature;

import java.util.ArrayList;
import java.util.List;
import org.rigidparts.core.CurveDistance;
import org.rigidparts.core.Icp;
import org.rigidparts.core.KdTree;
import org.rigidparts.core.IntList;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RegionGrowing;
import org.rigidparts.core.RigidTransform;

/**
 * Parts made of pieces apart (our addition). Two limbs side by side that
 * happen to move alike, a thigh and the neighbouring leg's shin say, can end
 * up as one part: one motion carries both within the residual threshold, and
 * the refinement only splits pieces that lie far apart (see
 * GlobalRefinement's link radius). A rigid part of a hull is one connected
 * piece, so a part whose pose-1 points fall into several pieces is proposed
 * split: every piece large enough to be a part gets its own motion,
 * registered on the part's pose-2 points, for the refinement and the energy
 * to keep or drop.
 */
final class PieceSplits {
    private final PointSet o1;
    private final PointSet o2;
    private final double tau;
    private final double reach;
    private final double linkRadius;
    private final int minPart1;
    private final Icp icp;

    /**
     * @param linkRadius pose-1 points closer than this are in one piece
     * @param icp the registration of a piece on its part's pose-2 points
     */
    PieceSplits(PointSet o1, PointSet o2, double tau, double reach, double linkRadius, int minPart1, Icp icp) {
        this.o1 = o1;
        this.o2 = o2;
        this.tau = tau;
        this.reach = reach;
        this.linkRadius = linkRadius;
        this.minPart1 = minPart1;
        this.icp = icp;
    }

    /** One part split into its pieces: the pose-1 members and motion of each piece, the largest first. */
    static final class Proposal {
        final int part;
        final List<int[]> pieces;
        final List<RigidTransform> motions;
        /** The cost the pieces' own motions save against the part's, in unexplained pose-1 points. */
        final double gain;

        Proposal(int part, List<int[]> pieces, List<RigidTransform> motions, double gain) {
            this.part = part;
            this.pieces = pieces;
            this.motions = motions;
            this.gain = gain;
        }
    }

    /** A proposal for every part in two or more pieces of a part's size, largest gain first. */
    List<Proposal> propose(int[] labels1, int[] labels2, RigidTransform[] motions) {
        List<Proposal> out = new ArrayList<>();
        for (int k = 1; k < motions.length; k++) {
            Proposal p = propose(k, labels1, labels2, motions[k]);
            // pieces that their own motions explain no better are one part as far as the points tell
            if (p != null && p.gain > 0) {
                out.add(p);
            }
        }
        out.sort((a, b) -> Double.compare(b.gain, a.gain));
        return out;
    }

    private Proposal propose(int k, int[] labels1, int[] labels2, RigidTransform motion) {
        int[] m1 = IntList.indicesOf(labels1, k), m2 = IntList.indicesOf(labels2, k);
        if (m1.length < 2 * minPart1 || m2.length < 2) {
            return null;
        }
        PointSet part1 = o1.subset(m1), part2 = o2.subset(m2);
        RegionGrowing.Components c = RegionGrowing.grow(part1, linkRadius);
        List<int[]> pieces = new ArrayList<>();
        for (int piece = 0; piece < c.count(); piece++) {
            if (c.size(piece) >= minPart1) {
                pieces.add(c.members(piece));
            }
        }
        if (pieces.size() < 2) {
            return null;
        }
        pieces.sort((a, b) -> Integer.compare(b.length, a.length));
        CurveDistance target = new CurveDistance(part2, reach);
        KdTree part2Tree = new KdTree(part2); // every piece registers onto the same points
        List<int[]> members = new ArrayList<>();
        List<RigidTransform> fits = new ArrayList<>();
        double gain = 0;
        for (int[] piece : pieces) {
            RigidTransform fit = icp.align(part1.subset(piece), part2Tree, motion);
            int[] global = new int[piece.length];
            for (int q = 0; q < piece.length; q++) {
                global[q] = m1[piece[q]];
                gain += cost(target, motion, global[q]) - cost(target, fit, global[q]);
            }
            members.add(global);
            fits.add(fit);
        }
        return new Proposal(k, members, fits, gain);
    }

    /** The refinement's point cost: squared curve residual over tau squared, at most 1. */
    private double cost(CurveDistance target, RigidTransform t, int i) {
        double x = o1.x(i), y = o1.y(i);
        double e = target.distanceAtMost(t.applyX(x, y), t.applyY(x, y), tau);
        return e < tau ? e * e / (tau * tau) : 1.0;
    }
}
