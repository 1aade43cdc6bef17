package org.rigidparts.core;

/**
 * Distance from a query to the curve that a set of hull points samples, not
 * to the nearest sample. Each point is joined to its nearest neighbour and to
 * the nearest neighbour on its other side, which makes a local polyline; the
 * distance is the one to the closest of the two segments at the nearest
 * point. On hulls sampled every 7-10 px the nearest-sample distance has a
 * floor of about half the spacing, the curve distance does not, so a small
 * turn of a part stays visible.
 */
public final class CurveDistance {
    /**
     * Widest gap a hull curve bridges, in point spacings, as every method
     * builds its curves: a tracing's missed point or two stays one curve.
     */
    public static final double REACH_SPACINGS = 3.0;
    private final PointSet points;
    private final GridIndex index;
    /** The two curve neighbours of each point, -1 where there is none. */
    private final int[] left;
    private final int[] right;
    private final double reach;
    /**
     * Per sample, a quarter of the squared distance to the nearest other
     * sample (its first curve neighbour), a little less; (reach / 2)^2 where
     * none lies within reach. A query closer than that to a sample has it as
     * its nearest sample: see {@link #footWithin(double, double, double, double[], int)}.
     */
    private double[] safe2;
    /**
     * The longest segment of the curve, at most the reach; squared and
     * quartered, as {@link #searchRadius} needs it. Set with {@link #safe2}.
     */
    private double halfLink2;
    /** The samples' bounding box: a query beyond it by more than the search radius needs no grid lookup. */
    private final double minX;
    private final double minY;
    private final double maxX;
    private final double maxY;

    /**
     * @param reach how far a curve neighbour may be, px: a gap wider than this
     *        is not bridged (two or three times the point spacing)
     */
    public CurveDistance(PointSet points, double reach) {
        this(points, reach, new int[points.size()], new int[points.size()]);
        int n = points.size();
        for (int i = 0; i < n; i++) {
            link(i);
        }
        finishLinks();
    }

    private CurveDistance(PointSet points, double reach, int[] left, int[] right) {
        this.points = points;
        this.reach = reach;
        this.index = new GridIndex(points, Math.max(1.0, reach / 2));
        double[] b = points.bounds();
        minX = b[0];
        minY = b[1];
        maxX = b[2];
        maxY = b[3];
        this.left = left;
        this.right = right;
    }

    /**
     * The curve of some of these points, {@code members} in ascending order:
     * the same as a new CurveDistance of their subset, built faster. A point
     * whose two curve neighbours are both members keeps them (the nearest
     * point of the whole set is the nearest member, ties alike, since the
     * members keep their order); only the others are searched again.
     */
    public CurveDistance subset(int[] members) {
        PointSet sub = points.subset(members);
        int[] local = new int[points.size()];
        java.util.Arrays.fill(local, -1);
        for (int k = 0; k < members.length; k++) {
            local[members[k]] = k;
        }
        int[] l = new int[members.length], r = new int[members.length];
        CurveDistance out = new CurveDistance(sub, reach, l, r);
        for (int k = 0; k < members.length; k++) {
            int i = members[k], a = left[i], b = right[i];
            if (a < 0) {
                l[k] = -1; // no neighbour within reach in the whole set, none among the members
                r[k] = -1;
            } else if (local[a] >= 0 && (b < 0 || local[b] >= 0)) {
                l[k] = local[a];
                r[k] = b < 0 ? -1 : local[b];
            } else {
                out.link(k);
            }
        }
        out.finishLinks();
        return out;
    }

    /**
     * What the queries need of the links once they are all made: see
     * {@link #safe2} and {@link #halfLink2}. For safe2, the first curve
     * neighbour is the nearest other sample (ties to the lower index), and
     * none within reach means the nearest is farther than the reach. The
     * margin keeps the test clear of rounding; a duplicate sample gets 0,
     * which no query passes.
     */
    private void finishLinks() {
        int n = points.size();
        double[] safe = new double[n];
        double longest2 = 0;
        for (int i = 0; i < n; i++) {
            double d2 = left[i] < 0 ? reach * reach : d2(points, left[i], points.x(i), points.y(i));
            safe[i] = 0.25 * d2 * (1 - 1e-9);
            if (left[i] >= 0) {
                longest2 = Math.max(longest2, d2);
            }
            if (right[i] >= 0) {
                longest2 = Math.max(longest2, d2(points, right[i], points.x(i), points.y(i)));
            }
        }
        safe2 = safe;
        halfLink2 = 0.25 * longest2;
    }

    /** Finds the two curve neighbours of point i. */
    private void link(int i) {
        final double reach2 = reach * reach;
        final int self = i;
        final double px = points.x(i), py = points.y(i);
        int a = index.nearestExcluding(px, py, i);
        if (a < 0 || d2(points, a, px, py) > reach2) {
            left[i] = -1;
            right[i] = -1;
            return;
        }
        final double ax = points.x(a) - px, ay = points.y(a) - py;
        final int[] best = {-1};
        final double[] bestD2 = {Double.POSITIVE_INFINITY};
        index.forEachWithin(px, py, reach, j -> {
            if (j == self) {
                return;
            }
            double bx = points.x(j) - px, by = points.y(j) - py;
            double dd = bx * bx + by * by;
            if (bx * ax + by * ay < 0 && (dd < bestD2[0] || (dd == bestD2[0] && j < best[0]))) {
                bestD2[0] = dd;
                best[0] = j;
            }
        });
        left[i] = a;
        right[i] = best[0];
    }

    /** Widest gap a curve segment bridges, px. */
    public double reach() {
        return reach;
    }

    public PointSet points() {
        return points;
    }

    public GridIndex index() {
        return index;
    }

    /** Distance from (x, y) to the local curve at the nearest point; +infinity for an empty set. */
    public double distance(double x, double y) {
        int q = index.nearest(x, y);
        if (q < 0) {
            return Double.POSITIVE_INFINITY;
        }
        return Math.sqrt(footDistance2(q, x, y, null));
    }

    /**
     * As {@link #distance}, but +infinity whenever the distance exceeds
     * {@code cap}. Far queries are answered from a few grid cells: see
     * {@link #searchRadius}.
     */
    public double distanceAtMost(double x, double y, double cap) {
        double radius = searchRadius(cap);
        if (beyondBox(x, y, radius)) {
            return Double.POSITIVE_INFINITY;
        }
        return distanceVia(index.nearestWithin(x, y, radius), x, y, cap);
    }

    /** The curve distance at nearest sample q (-1: none near enough), +infinity beyond {@code cap}. */
    private double distanceVia(int q, double x, double y, double cap) {
        if (q < 0) {
            return Double.POSITIVE_INFINITY;
        }
        double d = Math.sqrt(footDistance2(q, x, y, null));
        return d <= cap ? d : Double.POSITIVE_INFINITY;
    }

    /**
     * As {@link #foot}, for a query that counts only when the curve lies
     * within {@code cap}: returns -1, and leaves {@code foot} alone, when no
     * sample lies within {@link #searchRadius}, so that the curve is farther
     * than {@code cap}.
     */
    public int footWithin(double x, double y, double cap, double[] foot) {
        return footWithin(x, y, cap, foot, -1);
    }

    /**
     * As {@link #footWithin(double, double, double, double[])}, the same
     * answer, with {@code guess} a sample that is likely the nearest (the
     * last answer for a query that has moved a little), or -1. A query
     * closer to the guess than half the guess's distance to any other
     * sample has the guess as its nearest sample by the triangle
     * inequality, with no tie, and needs no grid search.
     */
    public int footWithin(double x, double y, double cap, double[] foot, int guess) {
        double radius = searchRadius(cap);
        if (beyondBox(x, y, radius)) {
            return -1;
        }
        int q = nearestWithin(x, y, radius, guess);
        if (q >= 0) {
            footDistance2(q, x, y, foot);
        }
        return q;
    }

    /**
     * As {@link #distanceAtMost(double, double, double)}, the same number,
     * with {@code near[slot]} the guess of
     * {@link #footWithin(double, double, double, double[], int)}; the nearest
     * sample found (-1 for none within reach of the cap) is written back
     * there for the next query of the same point.
     */
    public double distanceAtMost(double x, double y, double cap, int[] near, int slot) {
        double radius = searchRadius(cap);
        if (beyondBox(x, y, radius)) {
            near[slot] = -1;
            return Double.POSITIVE_INFINITY;
        }
        int q = nearestWithin(x, y, radius, near[slot]);
        near[slot] = q;
        return distanceVia(q, x, y, cap);
    }

    /** The grid's nearestWithin, answered by {@code guess} (or -1) where it is sure to be the nearest. */
    private int nearestWithin(double x, double y, double radius, int guess) {
        if (guess >= 0) {
            double dx = points.x(guess) - x, dy = points.y(guess) - y;
            double d2 = dx * dx + dy * dy;
            if (d2 < safe2[guess]) {
                // the grid's own test of its nearest point against the radius
                return d2 > radius * radius ? -1 : guess;
            }
        }
        return index.nearestWithin(x, y, radius);
    }

    /**
     * The point of the local curve closest to (x, y), written into {@code foot}
     * as {x, y}; returns the nearest sample's index, -1 for an empty set.
     */
    public int foot(double x, double y, double[] foot) {
        int q = index.nearest(x, y);
        if (q >= 0) {
            footDistance2(q, x, y, foot);
        }
        return q;
    }

    /**
     * How far the nearest sample may lie when the curve is within
     * {@code cap}: sqrt(cap^2 + (L / 2)^2), L the longest segment of this
     * curve, with a margin for rounding. The distance is measured at the
     * nearest sample q, d away, to q and to its two segments. Each segment
     * is at most L long and both its ends are at least d away (q is the
     * nearest), so no point of it is nearer than sqrt(d^2 - (L / 2)^2). A
     * query whose nearest sample lies farther than this radius therefore has
     * no curve within cap. On hulls the longest segment is about half the
     * reach, which keeps the grid query to a few cells.
     */
    private double searchRadius(double cap) {
        return Math.sqrt(cap * cap + halfLink2) * (1 + 1e-9) + 1e-9;
    }

    /**
     * Whether (x, y) lies farther than {@code radius} outside the samples'
     * bounding box, so that no sample is within it: most queries of a motion
     * against a part far from where it carries the point end here. An empty
     * set (NaN box) never does.
     */
    private boolean beyondBox(double x, double y, double radius) {
        double lim = radius * (1 + 1e-9) + 1e-9;
        return x < minX - lim || x > maxX + lim || y < minY - lim || y > maxY + lim;
    }

    private double footDistance2(int q, double x, double y, double[] foot) {
        double qx = points.x(q), qy = points.y(q);
        double best = (x - qx) * (x - qx) + (y - qy) * (y - qy);
        double fx = qx, fy = qy;
        for (int side = 0; side < 2; side++) {
            int o = side == 0 ? left[q] : right[q];
            if (o < 0) {
                continue;
            }
            double sx = points.x(o) - qx, sy = points.y(o) - qy;
            double len2 = sx * sx + sy * sy;
            double t = ((x - qx) * sx + (y - qy) * sy) / len2;
            if (t <= 0 || t >= 1) {
                continue;
            }
            double cx = qx + t * sx, cy = qy + t * sy;
            double d = (x - cx) * (x - cx) + (y - cy) * (y - cy);
            if (d < best) {
                best = d;
                fx = cx;
                fy = cy;
            }
        }
        if (foot != null) {
            foot[0] = fx;
            foot[1] = fy;
        }
        return best;
    }

    /**
     * How far the samples stray from the curve through their neighbours: the
     * median over points with two curve neighbours of the distance from the
     * point to the chord between them. A smooth hull sampled every s px with
     * bends of radius R gives about s^2 / 8R; pixel steps add their own. It is
     * the residual that a perfect motion still leaves, from the data alone.
     */
    public double roughness() {
        double[] d = new double[points.size()];
        int n = 0;
        for (int i = 0; i < points.size(); i++) {
            int a = left[i], b = right[i];
            if (a < 0 || b < 0) {
                continue;
            }
            double ax = points.x(a), ay = points.y(a);
            double sx = points.x(b) - ax, sy = points.y(b) - ay;
            double len = Math.hypot(sx, sy);
            if (len == 0) {
                continue;
            }
            d[n++] = Math.abs((points.x(i) - ax) * sy - (points.y(i) - ay) * sx) / len;
        }
        if (n == 0) {
            return 0;
        }
        java.util.Arrays.sort(d, 0, n);
        return d[n / 2];
    }

    private static double d2(PointSet p, int i, double x, double y) {
        double dx = p.x(i) - x, dy = p.y(i) - y;
        return dx * dx + dy * dy;
    }
}
