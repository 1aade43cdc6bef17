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
     * Which points of a pose their own part's motion does not carry onto the
     * other pose's points of that part within tau (unassigned points too).
     */
    boolean[] unexplained(int pose, int[] labels1, int[] labels2, RigidTransform[] motions) {
        PointSet here = pose == 1 ? o1 : o2, there = pose == 1 ? o2 : o1;
        int[] own = pose == 1 ? labels1 : labels2, other = pose == 1 ? labels2 : labels1;
        boolean[] out = new boolean[here.size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = own[i] <= 0;
        }
        for (int k = 1; k < motions.length; k++) {
            int[] m = IntList.indicesOf(other, k);
            CurveDistance target = m.length == 0 ? null : new CurveDistance(there.subset(m), reach);
            RigidTransform t = pose == 1 ? motions[k] : motions[k].inverse();
            for (int i = 0; i < out.length; i++) {
                if (own[i] == k) {
                    double x = here.x(i), y = here.y(i);
                    out[i] = target == null || target.distanceAtMost(t.applyX(x, y), t.applyY(x, y), tau) >= tau;
                }
            }
        }
        return out;
    }

    /** The connected pieces of unexplained pose-1 points, largest first, each of at least a part's size. */
    List<int[]> unexplainedPieces(boolean[] unexplained1) {
        RegionGrowing.Components c = RegionGrowing.grow(o1, new GridIndex(o1, growRadius), growRadius, unexplained1);
        List<int[]> pieces = new ArrayList<>();
        for (int k = 0; k < c.count(); k++) {
            if (c.size(k) >= minPart) {
                pieces.add(c.members(k));
            }
        }
        pieces.sort((a, b) -> Integer.compare(b.length, a.length));
        return pieces;
    }

    /**
     * The patch hypothesis that carries most of a piece onto the unexplained
     * pose-2 points, or null when none carries a part's worth. A missed part
     * is unexplained in both poses; scoring against the explained points too
     * would let a piece land on a part already found that looks alike, such
     * as the other arm.
     *
     * @param unexplained2 the pose-2 points that may take the new part
     */
    Proposal propose(int[] piece, boolean[] unexplained2) {
        int[] free2 = indicesOf(unexplained2);
        if (free2.length < minPart) {
            return null;
        }
        CurveDistance target = new CurveDistance(o2.subset(free2), reach);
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
                count += target.distanceAtMost(t.applyX(x, y), t.applyY(x, y), tau) < tau ? 1 : 0;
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
            if (target.distanceAtMost(mx[k], my[k], tau) < tau) {
                m1.add(i);
            }
        }
        PointSet moved = new PointSet(mx, my);
        GridIndex movedIndex = new GridIndex(moved, Math.max(1.0, tau));
        IntList m2 = new IntList();
        for (int j : free2) {
            if (movedIndex.anyWithin(o2.x(j), o2.y(j), tau)) {
                m2.add(j);
            }
        }
        return new Proposal(m1.toArray(), m2.toArray(), best);
    }

    private static int[] indicesOf(boolean[] mask) {
        IntList out = new IntList();
        for (int i = 0; i < mask.length; i++) {
            if (mask[i]) {
                out.add(i);
            }
        }
        return out.toArray();
    }
}
