package org.rigidparts.select;

import java.util.List;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

/**
 * The kinematic term of the energy: two parts that touch in pose 1 should
 * be joined, so their relative motion should have a fixed point near where
 * they touch (thesis 3.4 places joints there). A pair pays
 * {@code cost * min(1, (gap / tolerance)^2)}, where the gap is the smaller of
 * how far the two motions carry the contact apart and how far the relative
 * motion's fixed point lies from it: the first is small for parts that
 * hardly turned against each other, the second for parts that turned a lot.
 * Without this term two alike limbs may trade places between the poses at
 * no cost in the data.
 */
final class Kinematics {
    /** Below this relative turn the fixed point is too ill-conditioned to read. */
    static final double MIN_TURN = Math.toRadians(2);

    private final MotionEnergy data;
    private final NeighbourGraph graph;
    private final double tolerance;
    private final double cost;

    Kinematics(MotionEnergy data, NeighbourGraph graph, double tolerance, double cost) {
        this.data = data;
        this.graph = graph;
        this.tolerance = tolerance;
        this.cost = cost;
    }

    /**
     * Where labels touch in pose 1: per pair (a * m + b, a < b) the number of
     * edges, their mid-points' sums, and the contact's two ends: the mid-point
     * farthest from the mean, and the one farthest from that.
     */
    static final class Contacts {
        final int m;
        final int[] count;
        final double[] sx;
        final double[] sy;
        /** Per pair, the ends (x0, y0, x1, y1) at 4 * pair. */
        final double[] ends;

        Contacts(int m) {
            this.m = m;
            count = new int[m * m];
            sx = new double[m * m];
            sy = new double[m * m];
            ends = new double[4 * m * m];
        }

        double x(int a, int b) {
            int k = Math.min(a, b) * m + Math.max(a, b);
            return sx[k] / count[k];
        }

        double y(int a, int b) {
            int k = Math.min(a, b) * m + Math.max(a, b);
            return sy[k] / count[k];
        }

        /** End 0 or 1 of the contact of a and b: its x at 2 * end, its y at 2 * end + 1. */
        double end(int a, int b, int coordinate) {
            return ends[4 * (Math.min(a, b) * m + Math.max(a, b)) + coordinate];
        }

        boolean touch(int a, int b) {
            return count[Math.min(a, b) * m + Math.max(a, b)] > 0;
        }

        /**
         * The contacts of labels 1..m-1 over the graph's pose-1 edges;
         * {@code labels} is indexed by node, and only its pose-1 nodes are read.
         */
        static Contacts of(NeighbourGraph graph, PointSet pose1, int[] labels, int m) {
            Contacts c = new Contacts(m);
            int n1 = pose1.size();
            int[] pair = new int[graph.edges];
            for (int e = 0; e < graph.edges; e++) {
                int p = graph.a[e], q = graph.b[e];
                pair[e] = -1;
                if (p >= n1 || q >= n1) {
                    continue;
                }
                int fa = labels[p], fb = labels[q];
                if (fa == fb || fa == 0 || fb == 0) {
                    continue;
                }
                int k = Math.min(fa, fb) * m + Math.max(fa, fb);
                pair[e] = k;
                c.count[k]++;
                c.sx[k] += 0.5 * (pose1.x(p) + pose1.x(q));
                c.sy[k] += 0.5 * (pose1.y(p) + pose1.y(q));
            }
            double[] far = new double[m * m];
            for (int pass = 0; pass < 2; pass++) {
                java.util.Arrays.fill(far, -1);
                for (int e = 0; e < graph.edges; e++) {
                    int k = pair[e];
                    if (k < 0) {
                        continue;
                    }
                    double x = 0.5 * (pose1.x(graph.a[e]) + pose1.x(graph.b[e]));
                    double y = 0.5 * (pose1.y(graph.a[e]) + pose1.y(graph.b[e]));
                    double ox = pass == 0 ? c.sx[k] / c.count[k] : c.ends[4 * k];
                    double oy = pass == 0 ? c.sy[k] / c.count[k] : c.ends[4 * k + 1];
                    double d = Math.hypot(x - ox, y - oy);
                    if (d > far[k]) {
                        far[k] = d;
                        c.ends[4 * k + 2 * pass] = x;
                        c.ends[4 * k + 2 * pass + 1] = y;
                    }
                }
            }
            return c;
        }
    }

    Contacts contacts(int[] labels, int m) {
        return Contacts.of(graph, data.pose1, labels, m);
    }

    /** The gap of two motions at a contact (x, y) in pose 1, px. */
    static double gap(RigidTransform a, RigidTransform b, double x, double y) {
        double apart = Math.hypot(a.applyX(x, y) - b.applyX(x, y), a.applyY(x, y) - b.applyY(x, y));
        double[] j = RigidTransform.commonPoint(a, b, MIN_TURN);
        return j == null ? apart : Math.min(apart, Math.hypot(j[0] - x, j[1] - y));
    }

    /** What a pair with this gap pays. */
    double pairCost(double gap) {
        double g = gap / tolerance;
        return cost * Math.min(1, g * g);
    }

    boolean joined(double gap) {
        return gap <= tolerance;
    }

    /** The term for labels and motions (motion k of label k + 1). */
    double energy(int[] labels, List<RigidTransform> motions) {
        int m = motions.size() + 1;
        Contacts c = contacts(labels, m);
        double e = 0;
        for (int a = 1; a < m; a++) {
            for (int b = a + 1; b < m; b++) {
                if (c.touch(a, b)) {
                    e += pairCost(gap(motions.get(a - 1), motions.get(b - 1), c.x(a, b), c.y(a, b)));
                }
            }
        }
        return e;
    }

    /**
     * The motion of a part (its pose-1 nodes) hinged to a parent where labels
     * a and b touch in pose 1: the joint rotation about the contact's mean or
     * either of its ends, whichever fits the part best, each refitted to the
     * part. A limb that lies along its neighbour touches it over its whole
     * length, with the hinge at one end; and the hull points at a joint lie a
     * joint's radius from the pivot, so a turn about any of them misses by
     * about that much until the refit mends it.
     */
    RigidTransform hingedMotion(int[] nodes1, RigidTransform parent, int a, int b, Contacts c) {
        double[] px = {c.x(a, b), c.end(a, b, 0), c.end(a, b, 2)};
        double[] py = {c.y(a, b), c.end(a, b, 1), c.end(a, b, 3)};
        MotionEnergy.Target whole = data.wholeHulls();
        RigidTransform best = null;
        double lowest = Double.POSITIVE_INFINITY;
        for (int i = 0; i < px.length; i++) {
            RigidTransform turned = jointRotation(nodes1, parent, px[i], py[i]);
            RigidTransform refitted = data.refit(nodes1, turned, whole);
            double ct = data.cost(turned, nodes1, whole), cr = data.cost(refitted, nodes1, whole);
            if (Math.min(ct, cr) < lowest) {
                lowest = Math.min(ct, cr);
                best = cr < ct ? refitted : turned;
            }
        }
        return best;
    }

    /**
     * The motion of a part joined to a parent at (x, y) in pose 1 (thesis
     * 4.2.6, joint rotation): the parent's motion after a turn about the
     * joint, the turn that best carries the part's pose-1 nodes onto the
     * pose-2 hull, in steps of 2 degrees, then of half a degree.
     */
    RigidTransform jointRotation(int[] nodes1, RigidTransform parent, double x, double y) {
        MotionEnergy.Target whole = data.wholeHulls();
        double best = Double.POSITIVE_INFINITY, bestAngle = 0;
        for (int step = 0; step < 180; step++) {
            double angle = Math.toRadians(2 * step);
            double c = data.costBelow(parent.after(RigidTransform.rotationAbout(angle, x, y)), nodes1, whole, best);
            if (c < best) {
                best = c;
                bestAngle = angle;
            }
        }
        double centre = bestAngle;
        for (int step = -3; step <= 3; step++) {
            double angle = centre + Math.toRadians(0.5 * step);
            double c = data.costBelow(parent.after(RigidTransform.rotationAbout(angle, x, y)), nodes1, whole, best);
            if (c < best) {
                best = c;
                bestAngle = angle;
            }
        }
        return parent.after(RigidTransform.rotationAbout(bestAngle, x, y));
    }
}
