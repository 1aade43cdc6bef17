package org.rigidparts.core;

/**
 * The two poses after cleaning: which input points belong to the object
 * (noise specks removed), and the estimated resolution. First stage shared
 * by both pipelines: load, then clean, then the pipeline stages.
 */
public final class PreparedPair {
    private final PointSet input1;
    private final PointSet input2;
    private final int[] kept1;
    private final int[] kept2;
    private final PointSet object1;
    private final PointSet object2;
    private final double resolution;
    /** The pair before thinning, or null when this is it. */
    private final PreparedPair full;

    private PreparedPair(PointSet input1, PointSet input2, int[] kept1, int[] kept2, double resolution,
            PreparedPair full) {
        this(input1, input2, kept1, kept2, input1.subset(kept1), input2.subset(kept2), resolution, full);
    }

    /** Object point k of a pose is where input point kept[k] was moved to (see {@link #centred}). */
    private PreparedPair(PointSet input1, PointSet input2, int[] kept1, int[] kept2, PointSet object1,
            PointSet object2, double resolution, PreparedPair full) {
        this.input1 = input1;
        this.input2 = input2;
        this.kept1 = kept1;
        this.kept2 = kept2;
        this.object1 = object1;
        this.object2 = object2;
        this.resolution = resolution;
        this.full = full;
    }

    /**
     * Estimates the resolution over each pose (thesis 3.1) and keeps the larger,
     * so thresholds suit the coarser pose; then removes noise per pose.
     *
     * @throws InputException when a pose has too few points before or after cleaning
     */
    public static PreparedPair prepare(PointSet pose1, PointSet pose2, SegmentationOptions options) {
        checkCount(pose1, 1, options.minPoints(), "");
        checkCount(pose2, 2, options.minPoints(), "");
        double r = Math.max(Resolution.medianNearestNeighbourDistance(pose1),
                Resolution.medianNearestNeighbourDistance(pose2));
        if (!(r > 0)) {
            // Duplicated points only: fall back to the pixel pitch.
            r = 1.0;
        }
        double radius = options.growRadius(r);
        int[] k1 = NoiseFilter.keep(pose1, radius, options.noiseKeepFraction());
        int[] k2 = NoiseFilter.keep(pose2, radius, options.noiseKeepFraction());
        PreparedPair p = new PreparedPair(pose1, pose2, k1, k2, r, null);
        checkCount(p.object1, 1, options.minPoints(), " after noise removal");
        checkCount(p.object2, 2, options.minPoints(), " after noise removal");
        return p;
    }

    /**
     * This pair with each pose thinned to at most {@code maxPoints} evenly
     * spread object points (see {@link Thinning}); itself when both poses are
     * that small already or {@code maxPoints} is 0. Both poses are thinned at
     * one spacing, so they stay sampled alike; the resolution is then
     * estimated again on the thinned poses, and everything derived from it
     * follows. {@link #inputLabels} gives every cleaned point the label of its
     * nearest working point.
     */
    public PreparedPair thinned(int maxPoints) {
        int most = Math.max(object1.size(), object2.size());
        if (maxPoints <= 0 || most <= maxPoints) {
            return this;
        }
        // a hull of n points at spacing r is about n r long: this spacing leaves about maxPoints
        double spacing = resolution * most / maxPoints;
        int[] w1 = null, w2 = null;
        for (int round = 0; round < 8; round++) {
            w1 = Thinning.poissonDisc(object1, spacing);
            w2 = Thinning.poissonDisc(object2, spacing);
            int got = Math.max(w1.length, w2.length);
            if (got <= maxPoints) {
                break;
            }
            spacing *= 1.05 * got / maxPoints;
        }
        return working(object1, object2, w1, w2, spacing);
    }

    /**
     * This pair with hulls drawn by a thick pen moved onto their centre
     * lines ({@link Centreline}) and sampled there at the resolution, as a
     * line one pixel wide would be; itself when both poses are thin. Labels
     * reach the other points as after {@link #thinned}: each takes its
     * nearest working point's.
     */
    public PreparedPair centred() {
        PointSet m1 = Centreline.of(object1, resolution), m2 = Centreline.of(object2, resolution);
        if (m1 == object1 && m2 == object2) {
            return this;
        }
        return working(m1, m2, Thinning.poissonDisc(m1, resolution), Thinning.poissonDisc(m2, resolution), resolution);
    }

    /**
     * The pair on points w1 and w2 of m1 and m2 (this pair's object points,
     * moved or not), each kept for the input point it came from, at the
     * resolution estimated on them ({@code fallback} if that is 0).
     */
    private PreparedPair working(PointSet m1, PointSet m2, int[] w1, int[] w2, double fallback) {
        int[] k1 = new int[w1.length], k2 = new int[w2.length];
        for (int k = 0; k < w1.length; k++) {
            k1[k] = kept1[w1[k]];
        }
        for (int k = 0; k < w2.length; k++) {
            k2[k] = kept2[w2[k]];
        }
        PointSet o1 = m1.subset(w1), o2 = m2.subset(w2);
        double r = Math.max(Resolution.medianNearestNeighbourDistance(o1), Resolution.medianNearestNeighbourDistance(o2));
        return new PreparedPair(input1, input2, k1, k2, o1, o2, r > 0 ? r : fallback, this);
    }

    /** True when this pair works on a thinned subset of the object points. */
    public boolean isThinned() {
        return full != null;
    }

    /** The resolution of the input poses, before any thinning. */
    public double inputResolution() {
        return full != null ? full.resolution : resolution;
    }

    private static void checkCount(PointSet p, int pose, int min, String when) {
        if (p.size() < min) {
            throw new InputException(String.format("Pose %d has %d point%s%s; at least %d are needed.",
                    pose, p.size(), p.size() == 1 ? "" : "s", when, min));
        }
    }

    public PointSet input(int pose) {
        return pose == 1 ? input1 : input2;
    }

    /** Object points of a pose, in input order; index k maps to input point {@link #inputIndex}. */
    public PointSet object(int pose) {
        return pose == 1 ? object1 : object2;
    }

    /** Input index of object point k. */
    public int inputIndex(int pose, int k) {
        return pose == 1 ? kept1[k] : kept2[k];
    }

    public double resolution() {
        return resolution;
    }

    /**
     * The object's size: the larger radius of gyration (RMS distance from the
     * centroid) of the two poses, px. Rotation invariant, and nearly
     * independent of the sampling.
     */
    public double scale() {
        return Math.max(gyration(object1), gyration(object2));
    }

    /** Radius of gyration: the RMS distance of the points from their centroid, px; 0 for no points. */
    public static double gyration(PointSet p) {
        Moments m = Moments.of(p);
        double s = 0;
        for (int i = 0; i < p.size(); i++) {
            double dx = p.x(i) - m.centroidX(), dy = p.y(i) - m.centroidY();
            s += dx * dx + dy * dy;
        }
        return p.size() == 0 ? 0 : Math.sqrt(s / p.size());
    }

    /** The pair before thinning; itself when it was not thinned. */
    public PreparedPair full() {
        return full != null ? full : this;
    }

    /**
     * Labels per working point spread to every object point of {@link #full}:
     * each takes the label of its nearest working point.
     */
    public int[] fullLabels(int pose, int[] objectLabels) {
        if (full == null) {
            return objectLabels.clone();
        }
        return carry(object(pose), objectLabels, full.object(pose), resolution);
    }

    /** Labels of {@code from} carried to the points {@code to}: each takes its nearest point's label. */
    public static int[] carry(PointSet from, int[] labels, PointSet to, double spacing) {
        GridIndex index = new GridIndex(from, Math.max(1.0, spacing));
        int[] out = new int[to.size()];
        for (int k = 0; k < to.size(); k++) {
            out[k] = labels[index.nearest(to.x(k), to.y(k))];
        }
        return out;
    }

    /**
     * Spreads labels given per object point to labels per input point (noise
     * = 0). After thinning, a cleaned point that is not a working point takes
     * the label of the nearest working point.
     */
    public int[] inputLabels(int pose, int[] objectLabels) {
        if (full != null) {
            return full.inputLabels(pose, fullLabels(pose, objectLabels));
        }
        int[] kept = pose == 1 ? kept1 : kept2;
        int[] out = new int[input(pose).size()];
        for (int k = 0; k < kept.length; k++) {
            out[kept[k]] = objectLabels[k];
        }
        return out;
    }
}
