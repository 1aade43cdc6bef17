package org.rigidparts.feature;

import java.util.ArrayList;
import java.util.List;
import org.rigidparts.core.CurveDistance;
import org.rigidparts.core.IntList;
import org.rigidparts.core.MemoKey;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

/**
 * Limbs hidden inside a part (our addition). When a limb turned little
 * against its neighbour, the neighbour's motion still carries most of the
 * limb within the residual threshold, so the discovery takes both as one part
 * and no piece of hull is left unexplained for MissedParts. Such a part is
 * explained worse towards the limb's end, the farther from the joint the
 * worse. Here every part is tried with a second motion that turns about a
 * pivot on its own hull (thesis 4.2.7's joint rotation, with the joint
 * unknown): the pivot and angle whose motion explains the most points better
 * than the part's own motion make a proposal, for the refinement and the
 * energy to keep or drop.
 */
final class LimbSplits {
    /** Pose-1 points scored per candidate, and pivots tried, per part at most. */
    static final int MAX_SCORED = 150;
    static final int MAX_PIVOTS = 40;
    /** Turns tried, in degrees either way: a joint moves by at least 10 degrees, by at most a half turn. */
    static final int ANGLE_STEP = 5;
    static final int MAX_ANGLE = 120;

    /**
     * Least gain of a proposal, in pose-1 points per point of the smallest
     * part: the energy counts both poses, which gain alike, so half a part's
     * worth here is about the price of the new part.
     */
    static final double MIN_GAIN = 0.5;

    private final PointSet o1;
    private final PointSet o2;
    private final double tau;
    private final double reach;
    private final int minPart1;
    private final int minPart2;

    LimbSplits(PointSet o1, PointSet o2, double tau, double reach, int minPart1, int minPart2) {
        this.o1 = o1;
        this.o2 = o2;
        this.tau = tau;
        this.reach = reach;
        this.minPart1 = minPart1;
        this.minPart2 = minPart2;
        this.made = new java.util.concurrent.ConcurrentHashMap<>();
    }

    /** A second motion inside a part: its points in both poses, the motion, the part it splits and the pivot. */
    static final class Proposal {
        final int parent;
        final int[] members1;
        final int[] members2;
        final RigidTransform motion;
        final double pivotX;
        final double pivotY;
        /** The cost the turned motion saves on the scored points, in unexplained points. */
        final double gain;

        Proposal(int parent, int[] members1, int[] members2, RigidTransform motion, double pivotX, double pivotY,
                double gain) {
            this.parent = parent;
            this.members1 = members1;
            this.members2 = members2;
            this.motion = motion;
            this.pivotX = pivotX;
            this.pivotY = pivotY;
            this.gain = gain;
        }
    }

    /** The best turn inside each part large enough to hold two, largest gain first. */
    List<Proposal> propose(int[] labels1, int[] labels2, RigidTransform[] motions) {
        List<Proposal> out = new ArrayList<>();
        for (int k = 1; k < motions.length; k++) {
            Proposal p = propose(k, labels1, labels2, motions[k]);
            if (p != null) {
                out.add(p);
            }
        }
        out.sort((a, b) -> Double.compare(b.gain, a.gain));
        return out;
    }

    private Proposal propose(int k, int[] labels1, int[] labels2, RigidTransform motion) {
        int[] m1 = IntList.indicesOf(labels1, k), m2 = IntList.indicesOf(labels2, k);
        if (m1.length < 2 * minPart1 || m2.length < 2 * minPart2) {
            return null;
        }
        MemoKey key = MemoKey.of(new int[][] {m1, m2}, motion, k);
        java.util.Optional<Proposal> known = made.get(key);
        if (known == null) {
            known = java.util.Optional.ofNullable(search(k, m1, m2, motion));
            made.putIfAbsent(key, known);
        }
        return known.orElse(null);
    }

    /**
     * The proposals made so far, by the part they split, its members and its
     * motion: the searches of a pair finish many of the same parts, and a
     * later round asks again for the parts the last one left alone.
     */
    private final java.util.Map<MemoKey, java.util.Optional<Proposal>> made;

    private Proposal search(int k, int[] m1, int[] m2, RigidTransform motion) {
        CurveDistance target = new CurveDistance(o2.subset(m2), reach);
        int[] scored = evenly(m1, MAX_SCORED), pivots = evenly(m1, MAX_PIVOTS);
        double[] own = new double[scored.length];
        double most = 0;
        for (int s = 0; s < scored.length; s++) {
            own[s] = cost(target, motion, scored[s]);
            most += own[s];
        }
        // no second motion can save more than the part's own cost: a part explained well is left alone
        if (most * m1.length / scored.length < MIN_GAIN * minPart1) {
            return null;
        }
        // only points the part's motion leaves a residual can gain
        IntList costly = new IntList();
        for (int s = 0; s < scored.length; s++) {
            if (own[s] > 0) {
                costly.add(s);
            }
        }
        int[] gaining = new int[costly.size()];
        double[] ownCost = new double[costly.size()];
        for (int c = 0; c < gaining.length; c++) {
            gaining[c] = scored[costly.get(c)];
            ownCost[c] = own[costly.get(c)];
        }
        Scoring scoring = new Scoring(gaining, ownCost);
        // every pivot with the coarse turns, then every pivot again with degree steps about the best turn
        double[] best = {0, 0, 0, 0}; // gain, x, y, turn in degrees
        for (int deg = -MAX_ANGLE; deg <= MAX_ANGLE; deg += ANGLE_STEP) {
            if (Math.abs(deg) >= 2 * ANGLE_STEP) { // not the part's own motion, give or take its noise
                tryTurns(pivots, scoring, target, motion, deg, best);
            }
        }
        double coarse = best[3];
        for (int deg = 1 - ANGLE_STEP; deg < ANGLE_STEP; deg++) {
            if (deg != 0) {
                tryTurns(pivots, scoring, target, motion, coarse + deg, best);
            }
        }
        // a joint's pivot lies inside the hull, up to a joint's radius from the nearest hull point
        for (double step = reach; step > reach / 8; step /= 2) {
            double cx = best[1], cy = best[2], ca = best[3];
            for (int iy = -1; iy <= 1; iy++) {
                for (int ix = -1; ix <= 1; ix++) {
                    for (int da = -1; da <= 1; da++) {
                        if (ix != 0 || iy != 0 || da != 0) {
                            tryTurn(cx + ix * step, cy + iy * step, scoring, target, motion,
                                    ca + da * step / reach, best);
                        }
                    }
                }
            }
        }
        double bestGain = best[0], bestX = best[1], bestY = best[2];
        double bestAngle = motion.angle() + Math.toRadians(best[3]);
        // in units of whole points of the part, not of the scored sample
        double gain = bestGain * m1.length / scored.length;
        if (gain < MIN_GAIN * minPart1) {
            return null;
        }
        RigidTransform t = LinkedPartSearch.about(bestX, bestY, motion, bestAngle);
        IntList a1 = new IntList(), a2 = new IntList();
        for (int i : m1) {
            double c = cost(target, t, i);
            if (c < 1 && c < cost(target, motion, i)) {
                a1.add(i);
            }
        }
        CurveDistance source = new CurveDistance(o1.subset(m1), reach);
        RigidTransform ti = t.inverse(), mi = motion.inverse();
        for (int j : m2) {
            double c = cost(source, ti, o2, j);
            if (c < 1 && c < cost(source, mi, o2, j)) {
                a2.add(j);
            }
        }
        if (a1.size() < minPart1 || a2.size() < 2) {
            return null;
        }
        return new Proposal(k, a1.toArray(), a2.toArray(), t, bestX, bestY, gain);
    }

    /** Offers every pivot turned by {@code deg} degrees against the part's own motion to {@code best}. */
    private void tryTurns(int[] pivots, Scoring scoring, CurveDistance target, RigidTransform motion, double deg,
            double[] best) {
        for (int pivot : pivots) {
            tryTurn(o1.x(pivot), o1.y(pivot), scoring, target, motion, deg, best);
        }
    }

    /**
     * The points a turn is scored on, with their costs under the part's own
     * motion, and the order in which a turn's terms are worked out: dearest
     * first. A point gains at most its own cost, so once the gains so far
     * and the own costs of the points left cannot reach the best, the turn
     * loses; the dear points, the limb's far end, are where a wrong turn
     * fails, and with them first the points left can promise little sooner.
     */
    private static final class Scoring {
        final int[] points;
        final double[] own;
        /** Slots of points and own, dearest first (ties by slot). */
        final int[] order;
        /** rest[m] = own[order[m]] + own[order[m + 1]] + ..., and rest[order.length] = 0. */
        final double[] rest;
        /** Each slot's gain under the turn being scored. */
        final double[] term;

        Scoring(int[] points, double[] own) {
            this.points = points;
            this.own = own;
            Integer[] o = new Integer[own.length];
            for (int k = 0; k < o.length; k++) {
                o[k] = k;
            }
            java.util.Arrays.sort(o, (a, b) -> own[a] != own[b] ? Double.compare(own[b], own[a])
                    : Integer.compare(a, b));
            order = new int[o.length];
            rest = new double[o.length + 1];
            for (int m = o.length - 1; m >= 0; m--) {
                order[m] = o[m];
                rest[m] = rest[m + 1] + own[o[m]];
            }
            term = new double[own.length];
        }
    }

    private void tryTurn(double px, double py, Scoring sc, CurveDistance target, RigidTransform motion, double deg,
            double[] best) {
        RigidTransform t = LinkedPartSearch.about(px, py, motion, motion.angle() + Math.toRadians(deg));
        double[] own = sc.own, term = sc.term, rest = sc.rest;
        double partial = 0;
        for (int m = 0; m < sc.order.length; m++) {
            // the margin is far above the sums' rounding, in this order or the slots'
            if (partial + rest[m] < best[0] - 1e-9) {
                return;
            }
            int s = sc.order[m];
            term[s] = Math.max(0, own[s] - cost(target, t, sc.points[s]));
            partial += term[s];
        }
        // the gain summed in slot order: the same number whichever order the terms were found in
        double gain = 0;
        for (double g : term) {
            gain += g;
        }
        if (gain > best[0]) {
            best[0] = gain;
            best[1] = px;
            best[2] = py;
            best[3] = deg;
        }
    }

    private double cost(CurveDistance target, RigidTransform t, int i) {
        return cost(target, t, o1, i);
    }

    /** The refinement's point cost: squared curve residual over tau squared, at most 1. */
    private double cost(CurveDistance target, RigidTransform t, PointSet p, int i) {
        double x = p.x(i), y = p.y(i);
        double e = target.distanceAtMost(t.applyX(x, y), t.applyY(x, y), tau);
        return e < tau ? e * e / (tau * tau) : 1.0;
    }

    /** At most {@code most} of the members, evenly spread over their order. */
    private static int[] evenly(int[] members, int most) {
        if (members.length <= most) {
            return members;
        }
        int[] out = new int[most];
        for (int k = 0; k < most; k++) {
            out[k] = members[(int) ((long) k * members.length / most)];
        }
        return out;
    }
}
