package org.rigidparts.linear;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.rigidparts.core.GridIndex;
import org.rigidparts.core.Joint;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

/**
 * Joints between neighbouring parts (thesis 3.4). Two parts are neighbours
 * when points of both lie within the adjacency radius in both poses; a
 * contact in one pose only (an arm touching the body) is no joint. The
 * contact point is the mean of the k closest point pairs between the parts,
 * the thesis's estimate. It lies on the hull, not at the centre of the ball
 * joint, so where the parts' motions are known it is refined to the point
 * that both motions move alike, the definition that thesis 3.4 quotes from
 * Anguelov: T_a(j) = T_b(j).
 */
public final class JointEstimator {
    private final int neighbours;
    private final double radius;

    public JointEstimator(int neighbours, double radius) {
        this.neighbours = neighbours;
        this.radius = radius;
    }

    /**
     * @param labels1 part label per point of pose 1, 0 = none, at most {@code partCount}
     */
    public List<Joint> estimate(PointSet pose1, int[] labels1, PointSet pose2, int[] labels2, int partCount) {
        return estimate(pose1, labels1, pose2, labels2, partCount, null);
    }

    /**
     * @param motions rigid motion of each part from pose 1 to pose 2, indexed by
     *        label (entry 0 unused), or null to keep the contact estimate
     */
    public List<Joint> estimate(PointSet pose1, int[] labels1, PointSet pose2, int[] labels2, int partCount,
            RigidTransform[] motions) {
        double[] gyration = gyrationRadii(pose1, labels1, partCount);
        ClosestPairs c1 = closestPairs(pose1, labels1, partCount);
        ClosestPairs c2 = closestPairs(pose2, labels2, partCount);
        List<Joint> joints = new ArrayList<>();
        for (int[] ab : c1.touching()) {
            int a = ab[0], b = ab[1];
            if (c2.count(a, b) == 0) {
                continue;
            }
            double[] p1 = c1.mean(a, b);
            double[] p2 = c2.mean(a, b);
            double[] pivot = motions == null ? null : pivot(motions[a], motions[b], p1,
                    Math.min(gyration[a], gyration[b]));
            if (pivot != null) {
                p1 = pivot;
                p2 = new double[] {motions[a].applyX(pivot[0], pivot[1]), motions[a].applyY(pivot[0], pivot[1])};
            }
            joints.add(new Joint(joints.size() + 1, a, b, p1[0], p1[1], p2[0], p2[1]));
        }
        return joints;
    }

    /** Smallest relative rotation, radians, from which the pivot of two motions is well defined. */
    public static final double MIN_PIVOT_ANGLE = Math.toRadians(5);

    /**
     * The fixed point of the relative motion Tb^-1 Ta in pose 1, if the parts
     * turned against each other by at least {@link #MIN_PIVOT_ANGLE} and the
     * point lies within {@code reach} of the contact; else null.
     */
    public static double[] pivot(RigidTransform ta, RigidTransform tb, double[] contact, double reach) {
        double[] j = RigidTransform.commonPoint(ta, tb, MIN_PIVOT_ANGLE);
        if (j == null || Math.hypot(j[0] - contact[0], j[1] - contact[1]) > reach) {
            return null;
        }
        return j;
    }

    /**
     * Radius of gyration of each part in pose 1: how far a pivot may lie from
     * the contact and still belong to these two parts.
     */
    private static double[] gyrationRadii(PointSet p, int[] labels, int partCount) {
        double[] n = new double[partCount + 1], sx = new double[partCount + 1], sy = new double[partCount + 1];
        double[] sxx = new double[partCount + 1];
        for (int i = 0; i < p.size(); i++) {
            int l = labels[i];
            n[l]++;
            sx[l] += p.x(i);
            sy[l] += p.y(i);
            sxx[l] += p.x(i) * p.x(i) + p.y(i) * p.y(i);
        }
        double[] g = new double[partCount + 1];
        for (int l = 1; l <= partCount; l++) {
            if (n[l] > 0) {
                double mx = sx[l] / n[l], my = sy[l] / n[l];
                g[l] = Math.sqrt(Math.max(0, sxx[l] / n[l] - mx * mx - my * my));
            }
        }
        return g;
    }

    private ClosestPairs closestPairs(PointSet p, int[] labels, int partCount) {
        ClosestPairs pairs = new ClosestPairs(partCount, neighbours);
        GridIndex index = new GridIndex(p, radius);
        for (int i = 0; i < p.size(); i++) {
            final int li = labels[i];
            if (li == 0) {
                continue;
            }
            final int fi = i;
            index.forEachWithin(p.x(i), p.y(i), radius, j -> {
                int lj = labels[j];
                if (lj > li) {
                    double d2 = sq(p.x(fi) - p.x(j)) + sq(p.y(fi) - p.y(j));
                    pairs.offer(li, lj, d2, 0.5 * (p.x(fi) + p.x(j)), 0.5 * (p.y(fi) + p.y(j)));
                }
            });
        }
        return pairs;
    }

    private static double sq(double v) {
        return v * v;
    }

    /**
     * For each label pair that touches, the k closest point pairs seen so
     * far, kept in flat arrays. Only pairs that touch take room: a tree cut
     * into hundreds of leaves has tens of thousands of label pairs, and a
     * table over all of them would cost more to clear than to fill.
     */
    private static final class ClosestPairs {
        private final int m;
        private final int k;
        /** Open addressing: label pair (a * m + b) + 1 per slot, 0 for empty, and its place in the arrays below. */
        private int[] keys = new int[64];
        private int[] places = new int[64];
        private int pairs;
        private double[] dist;
        private double[] midX;
        private double[] midY;
        private int[] count;

        ClosestPairs(int partCount, int k) {
            this.m = partCount + 1;
            this.k = k;
            dist = new double[16 * k];
            midX = new double[16 * k];
            midY = new double[16 * k];
            count = new int[16];
        }

        /** The place of label pair a, b; -1 when absent and not to be added. */
        private int place(int a, int b, boolean add) {
            int key = a * m + b + 1;
            int mask = keys.length - 1;
            for (int h = mix(key) & mask;; h = (h + 1) & mask) {
                if (keys[h] == key) {
                    return places[h];
                }
                if (keys[h] == 0) {
                    if (!add) {
                        return -1;
                    }
                    keys[h] = key;
                    places[h] = pairs;
                    grow();
                    return pairs++;
                }
            }
        }

        private static int mix(int key) {
            int h = key * 0x9E3779B9;
            return h ^ (h >>> 16);
        }

        /** Room for one more pair, and a table at most half full. */
        private void grow() {
            if (pairs + 1 > count.length) {
                count = Arrays.copyOf(count, 2 * count.length);
                dist = Arrays.copyOf(dist, count.length * k);
                midX = Arrays.copyOf(midX, count.length * k);
                midY = Arrays.copyOf(midY, count.length * k);
            }
            if (2 * (pairs + 1) > keys.length) {
                int[] oldKeys = keys, oldPlaces = places;
                keys = new int[2 * oldKeys.length];
                places = new int[keys.length];
                int mask = keys.length - 1;
                for (int s = 0; s < oldKeys.length; s++) {
                    if (oldKeys[s] != 0) {
                        int h = mix(oldKeys[s]) & mask;
                        while (keys[h] != 0) {
                            h = (h + 1) & mask;
                        }
                        keys[h] = oldKeys[s];
                        places[h] = oldPlaces[s];
                    }
                }
            }
        }

        void offer(int a, int b, double d2, double x, double y) {
            int pair = place(a, b, true);
            int base = pair * k;
            int n = count[pair];
            int slot;
            if (n < k) {
                slot = n;
                count[pair] = n + 1;
            } else {
                slot = 0; // replace the farthest kept pair if this one is closer
                for (int s = 1; s < k; s++) {
                    if (dist[base + s] > dist[base + slot]) {
                        slot = s;
                    }
                }
                if (!(d2 < dist[base + slot])) {
                    return;
                }
            }
            dist[base + slot] = d2;
            midX[base + slot] = x;
            midY[base + slot] = y;
        }

        int count(int a, int b) {
            int pair = place(a, b, false);
            return pair < 0 ? 0 : count[pair];
        }

        /** The label pairs that touch, as {a, b}, in ascending order of a, then b. */
        List<int[]> touching() {
            int[] found = new int[pairs];
            int f = 0;
            for (int key : keys) {
                if (key != 0) {
                    found[f++] = key - 1;
                }
            }
            Arrays.sort(found);
            List<int[]> out = new ArrayList<>();
            for (int key : found) {
                out.add(new int[] {key / m, key % m});
            }
            return out;
        }

        double[] mean(int a, int b) {
            int pair = place(a, b, false);
            int n = count[pair];
            double sx = 0, sy = 0;
            for (int s = 0; s < n; s++) {
                sx += midX[pair * k + s];
                sy += midY[pair * k + s];
            }
            return new double[] {sx / n, sy / n};
        }
    }
}
