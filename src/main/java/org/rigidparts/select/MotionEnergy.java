package org.rigidparts.select;

import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.Map;
import org.rigidparts.core.CurveDistance;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Procrustes;
import org.rigidparts.core.RigidTransform;

/**
 * The data term of the energy: what it costs to say that a point moves with
 * a rigid motion T (pose 1 to pose 2). A pose-1 point costs its distance,
 * under T, to the curve of the pose-2 hull; a pose-2 point its distance,
 * under the inverse of T, to the pose-1 curve. So a part half hidden in one
 * pose is still explained from the other. The distance is measured in units
 * of the noise sigma, squared and truncated at {@link #TRUNCATION} sigma: a
 * point beyond that is unexplained, and costs what the outlier label costs.
 *
 * <p>Nodes are numbered as in {@link NeighbourGraph}: pose 1, then pose 2.
 * The moves price the same motions against the same held points again and
 * again (a drop leaves the other labels' points as they were), so the most
 * recent targets and cost columns are kept: a fifth fewer node costs on 26
 * tune pairs. A column handed out is shared and must not be written to, and
 * one instance serves one thread.
 */
final class MotionEnergy {
    /**
     * Residuals beyond three sigma are treated as unexplained: under Gaussian
     * noise 0.3 % of a part's own points lie beyond it, so truncating there
     * loses almost nothing and bounds what a wrong point can cost.
     */
    static final double TRUNCATION = 3.0;
    /**
     * Steps of a refit, each a correspondence to the curve and Procrustes,
     * with the distance a correspondence may span, in cutoffs: wide at first,
     * so that a motion off by more than the cutoff along a straight edge is
     * still pulled back by the part's corners, then down to the cutoff.
     */
    static final double[] REFIT_REACH = {4, 2, 1, 1};

    final PointSet pose1;
    final PointSet pose2;
    final CurveDistance curve1;
    final CurveDistance curve2;
    final int n1;
    final int n2;
    private final double sigma;
    private final Target whole;
    /** Columns kept: at most this many doubles (16 MB), and at most {@link #MOST_COLUMNS}. */
    private static final int KEPT_DOUBLES = 2_000_000;
    private static final int MOST_COLUMNS = 512;
    /** Targets kept: at most 64, fewer for large hulls (each holds up to two curves of its points). */
    private static final int MOST_TARGETS = 64;
    private static final int KEPT_TARGET_NODES = 256_000;
    private final Map<MaskKey, Target> targets;
    private final Map<ColumnKey, double[]> columns;
    private int targetsMade;

    MotionEnergy(CurveDistance curve1, CurveDistance curve2, double sigma) {
        this.curve1 = curve1;
        this.curve2 = curve2;
        this.pose1 = curve1.points();
        this.pose2 = curve2.points();
        this.n1 = pose1.size();
        this.n2 = pose2.size();
        this.sigma = sigma;
        this.whole = new Target(curve1, curve2, targetsMade++);
        this.targets = recent(Math.max(4, Math.min(MOST_TARGETS, KEPT_TARGET_NODES / Math.max(1, n1 + n2))));
        this.columns = recent(Math.max(16, Math.min(MOST_COLUMNS, KEPT_DOUBLES / Math.max(1, n1 + n2))));
    }

    private static <K, V> Map<K, V> recent(int capacity) {
        return new LinkedHashMap<K, V>(2 * capacity, 0.75f, true) {
            private static final long serialVersionUID = 1L;

            @Override
            protected boolean removeEldestEntry(Map.Entry<K, V> eldest) {
                return size() > capacity;
            }
        };
    }

    int nodes() {
        return n1 + n2;
    }

    double sigma() {
        return sigma;
    }

    /** The cost of a point no motion explains, and the most any point costs. */
    double outlierCost() {
        return TRUNCATION * TRUNCATION;
    }

    /** The distance in px beyond which a residual is truncated. */
    double cutoff() {
        return TRUNCATION * sigma;
    }

    /**
     * The curves a motion's points are measured against: the whole hulls, or
     * only the points that one part holds in each pose, so that a pose-1
     * point can follow a motion only onto that motion's own pose-2 points
     * (and the other way); an empty side explains nothing.
     */
    static final class Target {
        final CurveDistance on1;
        final CurveDistance on2;

        /** Which target of this energy it is, for the column cache. */
        private final int id;

        Target(CurveDistance on1, CurveDistance on2, int id) {
            this.on1 = on1;
            this.on2 = on2;
            this.id = id;
        }
    }

    Target wholeHulls() {
        return whole;
    }

    /** The target of the points flagged in {@code held} (nodes numbered as in {@link #nodes()}). */
    Target heldBy(boolean[] held) {
        return target(held, false);
    }

    /**
     * As {@link #heldBy}, on the pose-1 side only: a pose-2 point may follow
     * a motion only onto its label's pose-1 points, a pose-1 point onto any
     * of the pose-2 hull. For a move that trusts the pose-1 labels.
     */
    Target heldInPose1(boolean[] held) {
        return target(held, true);
    }

    private Target target(boolean[] held, boolean pose1Only) {
        MaskKey key = new MaskKey(held, pose1Only ? n1 : held.length, pose1Only);
        Target t = targets.get(key);
        if (t == null) {
            t = new Target(subset(curve1, held, 0, n1), pose1Only ? curve2 : subset(curve2, held, n1, n2),
                    targetsMade++);
            targets.put(key, t);
        }
        return t;
    }

    private static CurveDistance subset(CurveDistance curve, boolean[] held, int offset, int n) {
        int c = 0;
        for (int i = 0; i < n; i++) {
            c += held[offset + i] ? 1 : 0;
        }
        if (c == 0) {
            return null;
        }
        if (c == n) {
            return curve;
        }
        int[] members = new int[c];
        c = 0;
        for (int i = 0; i < n; i++) {
            if (held[offset + i]) {
                members[c++] = i;
            }
        }
        return curve.subset(members);
    }

    /** Each node's cost under motion t against the whole hulls, into {@code out} (length {@link #nodes()}). */
    void column(RigidTransform t, double[] out) {
        column(t, whole, out);
    }

    /** Each node's cost under motion t against {@code target}. */
    void column(RigidTransform t, Target target, double[] out) {
        RigidTransform back = t.inverse();
        for (int node = 0; node < out.length; node++) {
            out[node] = nodeCost(t, back, node, target);
        }
    }

    /** The summed cost of some nodes under motion t against {@code target}. */
    double cost(RigidTransform t, int[] nodes, Target target) {
        return costBelow(t, nodes, target, Double.POSITIVE_INFINITY);
    }

    /**
     * As {@link #cost}, but the sum stops once it reaches {@code bound}: a
     * search for the cheapest motion needs no more of a motion already as
     * dear as its best. Below the bound the same number as cost; at or above
     * it some number at least the bound (costs are never negative).
     */
    double costBelow(RigidTransform t, int[] nodes, Target target, double bound) {
        RigidTransform back = t.inverse();
        double sum = 0;
        for (int node : nodes) {
            sum += nodeCost(t, back, node, target);
            if (sum >= bound) {
                return sum;
            }
        }
        return sum;
    }

    /** One node's cost under t (whose inverse is {@code back}). */
    private double nodeCost(RigidTransform t, RigidTransform back, int node, Target target) {
        double cap = cutoff(), d;
        if (node < n1) {
            double x = pose1.x(node), y = pose1.y(node);
            d = target.on2 == null ? Double.POSITIVE_INFINITY
                    : target.on2.distanceAtMost(t.applyX(x, y), t.applyY(x, y), cap);
        } else {
            double x = pose2.x(node - n1), y = pose2.y(node - n1);
            d = target.on1 == null ? Double.POSITIVE_INFINITY
                    : target.on1.distanceAtMost(back.applyX(x, y), back.applyY(x, y), cap);
        }
        return d <= cap ? Math.min(outlierCost(), d * d / (sigma * sigma)) : outlierCost();
    }

    /** Each node's cost under t against {@code target}: shared, not to be written to. */
    double[] column(RigidTransform t, Target target) {
        ColumnKey key = new ColumnKey(t, target.id);
        double[] out = columns.get(key);
        if (out == null) {
            out = new double[nodes()];
            column(t, target, out);
            columns.put(key, out);
        }
        return out;
    }

    /** Each node's cost under t against the whole hulls: shared, not to be written to. */
    double[] column(RigidTransform t) {
        return column(t, whole);
    }

    /** A set of held nodes (the first {@code length}), as a key. */
    private static final class MaskKey {
        private final long[] bits;
        private final boolean pose1Only;
        private final int hash;

        MaskKey(boolean[] held, int length, boolean pose1Only) {
            bits = new long[(length + 63) >>> 6];
            for (int i = 0; i < length; i++) {
                if (held[i]) {
                    bits[i >>> 6] |= 1L << i;
                }
            }
            this.pose1Only = pose1Only;
            hash = 31 * Arrays.hashCode(bits) + (pose1Only ? 1 : 0);
        }

        @Override
        public boolean equals(Object o) {
            return o instanceof MaskKey && ((MaskKey) o).pose1Only == pose1Only && Arrays.equals(((MaskKey) o).bits, bits);
        }

        @Override
        public int hashCode() {
            return hash;
        }
    }

    /** A motion, by the exact parameters that fix it, and a target. */
    private static final class ColumnKey {
        private final long angle;
        private final long tx;
        private final long ty;
        private final int target;
        private final int hash;

        ColumnKey(RigidTransform t, int target) {
            angle = Double.doubleToLongBits(t.angle());
            tx = Double.doubleToLongBits(t.tx());
            ty = Double.doubleToLongBits(t.ty());
            this.target = target;
            hash = Arrays.hashCode(new long[] {angle, tx, ty, target});
        }

        @Override
        public boolean equals(Object o) {
            if (!(o instanceof ColumnKey)) {
                return false;
            }
            ColumnKey k = (ColumnKey) o;
            return k.angle == angle && k.tx == tx && k.ty == ty && k.target == target;
        }

        @Override
        public int hashCode() {
            return hash;
        }
    }

    /**
     * The motion refitted to some nodes (ascending): each within the cutoff
     * is paired with its foot on the other pose's curve (a pose-2 point with
     * the foot of its pre-image on pose 1), and Procrustes fits those pairs;
     * repeated at the reaches of {@link #REFIT_REACH}. The start comes back
     * when fewer than two nodes are within reach.
     */
    RigidTransform refit(int[] nodes, RigidTransform start, Target target) {
        int count = nodes.length;
        double[] ax = new double[count], ay = new double[count], bx = new double[count], by = new double[count];
        double[] w = new double[count];
        double[] foot = new double[2];
        RigidTransform t = start;
        for (double reach : REFIT_REACH) {
            double cap = reach * cutoff();
            int m = 0;
            RigidTransform back = t.inverse();
            for (int node : nodes) {
                if (node < n1) {
                    double x = pose1.x(node), y = pose1.y(node);
                    if (within(target.on2, t.applyX(x, y), t.applyY(x, y), cap, foot)) {
                        ax[m] = x;
                        ay[m] = y;
                        bx[m] = foot[0];
                        by[m] = foot[1];
                        m++;
                    }
                } else {
                    double x = pose2.x(node - n1), y = pose2.y(node - n1);
                    if (within(target.on1, back.applyX(x, y), back.applyY(x, y), cap, foot)) {
                        ax[m] = foot[0];
                        ay[m] = foot[1];
                        bx[m] = x;
                        by[m] = y;
                        m++;
                    }
                }
            }
            if (m < 2) {
                return t;
            }
            Arrays.fill(w, 0, m, 1.0);
            t = Procrustes.fitWeighted(ax, ay, bx, by, w, m);
        }
        return t;
    }

    /** Whether the curve passes within {@code cap} of (x, y); its foot is then in {@code foot}. */
    private static boolean within(CurveDistance curve, double x, double y, double cap, double[] foot) {
        if (curve == null || curve.footWithin(x, y, cap, foot) < 0) {
            return false;
        }
        double dx = foot[0] - x, dy = foot[1] - y;
        return dx * dx + dy * dy <= cap * cap;
    }
}
