package org.rigidparts.feature;

import org.rigidparts.core.GridIndex;
import org.rigidparts.core.Moments;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

/**
 * Detection of a linked part by rotation about its joint (thesis 4.2.7,
 * 4.3.4). The pose-1 cluster is moved so that its joint lies on the pose-2
 * joint and turned about it; each angle is scored by the weighted error of
 * eq. 4.13/4.14 as the thesis's code computes it: a point at distance d from
 * the joint has weight 1 - d / d_max, weights below W count as 0, and
 * e = sum of weight^2 times the squared distance to the closest pose-2 point.
 * (The equations as printed invert the weight, so that far points would
 * count most; the code and the results of 4.4, "only the closest 50 % of the
 * points count" for W = 0.5, agree with the form used here.)
 */
final class JointRotation {
    /** The search's result, and every angle it scored (for the debug picture). */
    static final class Result {
        final RigidTransform transform;
        final double angle;
        final double error;
        final double j1x;
        final double j1y;
        final double j2x;
        final double j2y;
        final double[] pathAngles;
        final double[] pathErrors;

        Result(RigidTransform transform, double angle, double error, double j1x, double j1y, double j2x, double j2y,
                double[] pathAngles, double[] pathErrors) {
            this.transform = transform;
            this.angle = angle;
            this.error = error;
            this.j1x = j1x;
            this.j1y = j1y;
            this.j2x = j2x;
            this.j2y = j2y;
            this.pathAngles = pathAngles;
            this.pathErrors = pathErrors;
        }
    }

    private final double minWeight;
    private final boolean greedy;

    JointRotation(double minWeight, boolean greedy) {
        this.minWeight = minWeight;
        this.greedy = greedy;
    }

    /**
     * Rotation about a fixed joint: {@code (j1x, j1y)} in pose 1 goes to
     * {@code (j2x, j2y)} in pose 2.
     */
    Result run(PointSet src, double j1x, double j1y, PointSet dst, GridIndex dstIndex, double j2x, double j2y) {
        Path path = new Path();
        Scorer f = remembered(scorer(src, j1x, j1y, j1x, j1y, dst, dstIndex, j2x, j2y, path));
        double best = greedy ? greedy(src, dst, f) : fullCircle(f, path);
        return result(best, f.score(best), j1x, j1y, j2x, j2y, path);
    }

    /**
     * Rotation about a joint that is only known roughly. A contact estimate
     * lies on the hull, up to a ball joint's radius from the true pivot, and
     * rotating about a wrong pivot leaves the part misaligned. The pivot moves
     * with the parent, so every candidate c within {@code reach} of the guess
     * is tried with c going to parent(c); the candidate and angle with the
     * least weighted mean error win, searched coarse to fine on a grid.
     */
    Result run(PointSet src, double g1x, double g1y, RigidTransform parent, PointSet dst, GridIndex dstIndex,
            double reach) {
        double cx = g1x, cy = g1y;
        double bestMean = Double.POSITIVE_INFINITY;
        double step = reach / 2;
        for (int level = 0; level < 3; level++) {
            int span = level == 0 ? 2 : 1;
            double ox = cx, oy = cy;
            for (int iy = -span; iy <= span; iy++) {
                for (int ix = -span; ix <= span; ix++) {
                    double px = ox + ix * step, py = oy + iy * step;
                    double qx = parent.applyX(px, py), qy = parent.applyY(px, py);
                    Scorer f = scorer(src, px, py, g1x, g1y, dst, dstIndex, qx, qy, null);
                    double mean = coarse(f)[1];
                    if (mean < bestMean) {
                        bestMean = mean;
                        cx = px;
                        cy = py;
                    }
                }
            }
            step /= 2;
        }
        double qx = parent.applyX(cx, cy), qy = parent.applyY(cx, cy);
        Path path = new Path();
        Scorer f = remembered(scorer(src, cx, cy, g1x, g1y, dst, dstIndex, qx, qy, path));
        double best = fullCircle(f, path);
        return result(best, f.score(best), cx, cy, qx, qy, path);
    }

    /**
     * Error of turning {@code src} by an angle about (j1x, j1y), placed at
     * (j2x, j2y); the weights of eq. 4.13 are taken about (wx, wy), the joint
     * estimate, so that errors about different pivot candidates compare.
     */
    private Scorer scorer(PointSet src, double j1x, double j1y, double wx, double wy, PointSet dst,
            GridIndex dstIndex, double j2x, double j2y, Path path) {
        int n = src.size();
        double[] rx = new double[n], ry = new double[n], w2 = new double[n];
        double dmax = 0;
        for (int i = 0; i < n; i++) {
            rx[i] = src.x(i) - j1x;
            ry[i] = src.y(i) - j1y;
            dmax = Math.max(dmax, Math.hypot(src.x(i) - wx, src.y(i) - wy));
        }
        double wsum = 0;
        int counted = 0;
        for (int i = 0; i < n; i++) {
            double dist = Math.hypot(src.x(i) - wx, src.y(i) - wy);
            double w = dmax == 0 ? 1 : 1 - dist / dmax; // thesis eq. 4.13, as in 4.3.4
            w2[i] = w < minWeight ? 0 : w * w;
            wsum += w2[i];
            counted += w2[i] > 0 ? 1 : 0;
        }
        // A pivot far from the cluster leaves (almost) no point with weight: no evidence at all.
        final double norm = counted >= Math.max(3, n / 5) ? wsum : Double.NaN;
        // Unbounded queries, far from every point at a wrong angle: the grid's ring search would
        // widen across the canvas where the tree descends. Each point's answer at the angle
        // tried before guides its next query (the same answer, found sooner).
        org.rigidparts.core.KdTree tree = dstIndex.tree();
        org.rigidparts.core.KdTree.Query query = new org.rigidparts.core.KdTree.Query();
        int[] last = new int[n];
        java.util.Arrays.fill(last, -1);
        return a -> {
            double c = Math.cos(a), s = Math.sin(a), e = 0;
            for (int i = 0; i < n; i++) {
                if (w2[i] == 0) {
                    continue;
                }
                double x = c * rx[i] - s * ry[i] + j2x, y = s * rx[i] + c * ry[i] + j2y;
                int j = tree.nearestFrom(x, y, last[i], query);
                last[i] = j;
                double dx = dst.x(j) - x, dy = dst.y(j) - y;
                e += w2[i] * (dx * dx + dy * dy); // thesis eq. 4.14
            }
            // the sum of eq. 4.14 divided by the total weight, so that pivots compare
            double mean = Double.isNaN(norm) ? Double.POSITIVE_INFINITY : e / norm;
            if (path != null) {
                path.add(a, mean);
            }
            return mean;
        };
    }

    private static Result result(double angle, double error, double j1x, double j1y, double j2x, double j2y,
            Path path) {
        double c = Math.cos(angle), s = Math.sin(angle);
        RigidTransform t = new RigidTransform(angle, j2x - (c * j1x - s * j1y), j2y - (s * j1x + c * j1y));
        return new Result(t, angle, error, j1x, j1y, j2x, j2y, path.angles(), path.errors());
    }

    /** The best of 72 angles 5 degrees apart, as {angle, error}. */
    private static double[] coarse(Scorer f) {
        double best = 0, bestE = Double.POSITIVE_INFINITY;
        double step = Math.toRadians(5);
        for (int k = 0; k < 72; k++) {
            double a = -Math.PI + k * step;
            double e = f.score(a);
            if (e < bestE) {
                bestE = e;
                best = a;
            }
        }
        return new double[] {best, bestE};
    }

    /** Coarse-to-fine over the whole circle: 5 degree steps, then 1, 0.25 and 0.05 degrees around the best. */
    private static double fullCircle(Scorer f, Path path) {
        double[] c = coarse(f);
        double best = c[0], bestE = c[1];
        double step = Math.toRadians(5);
        for (double fine : new double[] {1, 0.25, 0.05}) {
            double centre = best, span = step;
            step = Math.toRadians(fine);
            for (double a = centre - span; a <= centre + span + 1e-12; a += step) {
                double e = f.score(a);
                if (e < bestE) {
                    bestE = e;
                    best = a;
                }
            }
        }
        return best;
    }

    /**
     * The thesis's search (4.3.4): start from the angle that aligns the two
     * principal axes (either direction, the better one), then step 1 degree
     * in the direction of falling error until it rises.
     */
    private static double greedy(PointSet src, PointSet dst, Scorer f) {
        double a0 = Moments.of(dst).orientation() - Moments.of(src).orientation();
        double start = f.score(a0) <= f.score(a0 + Math.PI) ? a0 : a0 + Math.PI;
        double step = Math.toRadians(1);
        double e0 = f.score(start);
        double dir = f.score(start + step) < f.score(start - step) ? 1 : -1;
        double a = start, e = e0;
        for (int k = 0; k < 360; k++) {
            double next = f.score(a + dir * step);
            if (next >= e) {
                break;
            }
            a += dir * step;
            e = next;
        }
        return a;
    }

    private interface Scorer {
        double score(double angle);
    }

    /** Angles a {@link #remembered} scorer keeps the errors of. */
    static final int REMEMBERED = 4;

    /**
     * The scorer with the errors of the last few angles kept: the thesis's
     * walk scores its start twice, its first step twice and its end once
     * more for the result (39 of the 290 scorings with the thesis's
     * settings on ArticulatedBody3), and an angle's error is the same
     * number each time it is scored. Each angle goes into the path once.
     */
    private static Scorer remembered(Scorer f) {
        long[] angles = new long[REMEMBERED];
        double[] errors = new double[REMEMBERED];
        int[] kept = {0};
        return a -> {
            long bits = Double.doubleToRawLongBits(a);
            for (int k = 0; k < Math.min(kept[0], REMEMBERED); k++) {
                if (angles[k] == bits) {
                    return errors[k];
                }
            }
            double e = f.score(a);
            int slot = kept[0]++ % REMEMBERED;
            angles[slot] = bits;
            errors[slot] = e;
            return e;
        };
    }

    /** Angles and errors in the order they were scored. */
    private static final class Path {
        private double[] a = new double[64];
        private double[] e = new double[64];
        private int n;

        void add(double angle, double error) {
            if (n == a.length) {
                a = java.util.Arrays.copyOf(a, 2 * n);
                e = java.util.Arrays.copyOf(e, 2 * n);
            }
            a[n] = angle;
            e[n] = error;
            n++;
        }

        double[] angles() {
            return java.util.Arrays.copyOf(a, n);
        }

        double[] errors() {
            return java.util.Arrays.copyOf(e, n);
        }
    }
}
