package org.rigidparts.feature;

import java.util.ArrayList;
import java.util.List;
import org.rigidparts.core.CurveDistance;
import org.rigidparts.core.GridIndex;
import org.rigidparts.core.IntList;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RegionGrowing;
import org.rigidparts.core.RigidTransform;

/**
 * Motions for parts the discovery missed (our addition). The refinement can
 * only relabel points among the motions it is given; a part whose motion was
 * never found stays merged into a neighbour or unexplained. Its points then
 * show up as a connected piece of hull that no motion explains. For such a
 * piece, hull-patch hypotheses (see PatchAlignment) are scored on the piece
 * alone, and the best one that explains enough of it becomes a new part,
 * labelled in both poses, for the refinement to keep or drop.
 */
final class MissedParts {
    private final PointSet o1;
    private final PointSet o2;
    private final Normals n1;
    private final Normals n2;
    private final double tau;
    private final double growRadius;
    private final double patchRadius;
    private final double targetSpacing;
    private final double reach;
    private final int minPart;

    MissedParts(PointSet o1, PointSet o2, Normals n1, Normals n2, double tau, double growRadius, double patchRadius,
            double targetSpacing, double reach, int minPart) {
        this.o1 = o1;
        this.o2 = o2;
        this.n1 = n1;
        this.n2 = n2;
        this.tau = tau;
        this.growRadius = growRadius;
        this.patchRadius = patchRadius;
        this.targetSpacing = targetSpacing;
        this.reach = reach;
        this.minPart = minPart;
    }

    /** A proposal: the new part's pose-1 and pose-2 points and its motion. */
    static final class Proposal {
        final int[] members1;
        final int[] members2;
        final RigidTransform motion;

        Proposal(int[] members1, int[] members2, RigidTransform motion) {
            this.members1 = members1;
            this.members2 = members2;
            this.motion = motion;
        }
    }

    /**
     * The connected pieces of pose-1 points that their own part's motion does
     * not carry onto its pose-2 points within tau, largest first, each of at
     * least the smallest part's size.
     */
    List<int[]> unexplainedPieces(int[] labels1, int[] labels2, RigidTransform[] motions) {
        boolean[] unexplained = new boolean[o1.size()];
        for (int k = 1; k < motions.length; k++) {
            int[] m2 = IntList.indicesOf(labels2, k);
            CurveDistance target = m2.length == 0 ? null : new CurveDistance(o2.subset(m2), reach);
            RigidTransform t = motions[k];
            for (int i = 0; i < o1.size(); i++) {
                if (labels1[i] == k) {
                    double x = o1.x(i), y = o1.y(i);
                    unexplained[i] = target == null
                            || target.distanceAtMost(t.applyX(x, y), t.applyY(x, y), tau) >= tau;
                }
            }
        }
        for (int i = 0; i < o1.size(); i++) {
            unexplained[i] |= labels1[i] <= 0;
        }
        RegionGrowing.Components c = RegionGrowing.grow(o1, new GridIndex(o1, growRadius), growRadius, unexplained);
        List<int[]> pieces = new ArrayList<>();
        for (int k = 0; k < c.count(); k++) {
            if (c.size(k) >= minPart) {
                pieces.add(c.members(k));
            }
        }
        pieces.sort((a, b) -> Integer.compare(b.length, a.length));
        return pieces;
    }

    /** The best patch hypothesis for a piece, or null when none explains at least a part's worth of it. */
    Proposal propose(int[] piece, CurveDistance pose2) {
        Subset src = new Subset(o1, piece, growRadius);
        int[] all2 = IntList.range(o2.size());
        Subset dst = new Subset(o2, all2, growRadius);
        List<RigidTransform> hyps = new PatchAlignment(patchRadius, tau, targetSpacing)
                .hypotheses(src, IterativeSegmentation.tangents(n1, piece), dst,
                        IterativeSegmentation.tangents(n2, all2));
        RigidTransform best = null;
        int bestCount = 0;
        for (RigidTransform t : hyps) {
            int count = 0;
            for (int i : piece) {
                double x = o1.x(i), y = o1.y(i);
                count += pose2.distanceAtMost(t.applyX(x, y), t.applyY(x, y), tau) < tau ? 1 : 0;
            }
            if (count > bestCount) {
                bestCount = count;
                best = t;
            }
        }
        if (best == null || bestCount < minPart) {
            return null;
        }
        IntList m1 = new IntList();
        double[] mx = new double[piece.length], my = new double[piece.length];
        for (int k = 0; k < piece.length; k++) {
            int i = piece[k];
            double x = o1.x(i), y = o1.y(i);
            mx[k] = best.applyX(x, y);
            my[k] = best.applyY(x, y);
            if (pose2.distanceAtMost(mx[k], my[k], tau) < tau) {
                m1.add(i);
            }
        }
        PointSet moved = new PointSet(mx, my);
        GridIndex movedIndex = new GridIndex(moved, Math.max(1.0, tau));
        IntList m2 = new IntList();
        for (int j = 0; j < o2.size(); j++) {
            if (movedIndex.anyWithin(o2.x(j), o2.y(j), tau)) {
                m2.add(j);
            }
        }
        return new Proposal(m1.toArray(), m2.toArray(), best);
    }
}
