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

    private PreparedPair(PointSet input1, PointSet input2, int[] kept1, int[] kept2, double resolution) {
        this.input1 = input1;
        this.input2 = input2;
        this.kept1 = kept1;
        this.kept2 = kept2;
        this.object1 = input1.subset(kept1);
        this.object2 = input2.subset(kept2);
        this.resolution = resolution;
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
        PreparedPair p = new PreparedPair(pose1, pose2, k1, k2, r);
        checkCount(p.object1, 1, options.minPoints(), " after noise removal");
        checkCount(p.object2, 2, options.minPoints(), " after noise removal");
        return p;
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

    /** Spreads labels given per object point to labels per input point (noise = 0). */
    public int[] inputLabels(int pose, int[] objectLabels) {
        int[] kept = pose == 1 ? kept1 : kept2;
        int[] out = new int[input(pose).size()];
        for (int k = 0; k < kept.length; k++) {
            out[kept[k]] = objectLabels[k];
        }
        return out;
    }
}
