package org.rigidparts.core;

import java.util.Locale;

/**
 * All parameters of both pipelines, immutable. A distance or error threshold
 * left at {@link #AUTO} is derived from the estimated resolution r (the median
 * nearest-neighbour distance) by the documented rule in its resolver method;
 * see docs/parameters.md. Build with {@link #builder()}.
 */
public final class SegmentationOptions {
    /** Marks a parameter to be derived from the data. */
    public static final double AUTO = Double.NaN;

    private final double noiseKeepFraction;
    private final double growRadius;
    private final int minPoints;
    private final double matchThreshold;
    private final double matchNoiseFactor;
    private final double matchTrim;
    private final int icpIterations;
    private final int maxTreeDepth;
    private final int jointNeighbours;
    private final double adjacencyRadius;
    private final long seed;

    private SegmentationOptions(Builder b) {
        this.noiseKeepFraction = b.noiseKeepFraction;
        this.growRadius = b.growRadius;
        this.minPoints = b.minPoints;
        this.matchThreshold = b.matchThreshold;
        this.matchNoiseFactor = b.matchNoiseFactor;
        this.matchTrim = b.matchTrim;
        this.icpIterations = b.icpIterations;
        this.maxTreeDepth = b.maxTreeDepth;
        this.jointNeighbours = b.jointNeighbours;
        this.adjacencyRadius = b.adjacencyRadius;
        this.seed = b.seed;
    }

    public static SegmentationOptions defaults() {
        return builder().build();
    }

    public static Builder builder() {
        return new Builder();
    }

    public Builder toBuilder() {
        Builder b = new Builder();
        b.noiseKeepFraction = noiseKeepFraction;
        b.growRadius = growRadius;
        b.minPoints = minPoints;
        b.matchThreshold = matchThreshold;
        b.matchNoiseFactor = matchNoiseFactor;
        b.matchTrim = matchTrim;
        b.icpIterations = icpIterations;
        b.maxTreeDepth = maxTreeDepth;
        b.jointNeighbours = jointNeighbours;
        b.adjacencyRadius = adjacencyRadius;
        b.seed = seed;
        return b;
    }

    /** Clusters smaller than this fraction of the largest are noise (thesis 3.1 keeps only the largest). */
    public double noiseKeepFraction() {
        return noiseKeepFraction;
    }

    /** Region-growing link distance, px; auto: 2 r (thesis 3.1 threshold). */
    public double growRadius(double resolution) {
        return isAuto(growRadius) ? 2.0 * resolution : growRadius;
    }

    /** Fewest points a pose may have after noise removal. */
    public int minPoints() {
        return minPoints;
    }

    /**
     * Largest symmetric e_avg (px^2) at which two clusters match (thesis eq. 3.3).
     * Auto: k * (r^2 / 12 + 1 / 6), where r^2/12 is the expected squared distance
     * to the nearest sample of a curve sampled every r px, 1/6 px^2 is the pixel
     * rounding of both poses, and k = {@link #matchNoiseFactor()}.
     */
    public double matchThreshold(double resolution) {
        if (!isAuto(matchThreshold)) {
            return matchThreshold;
        }
        return matchNoiseFactor * (resolution * resolution / 12.0 + 1.0 / 6.0);
    }

    /** The multiple k of the sampling noise floor used by the auto match threshold. */
    public double matchNoiseFactor() {
        return matchNoiseFactor;
    }

    /**
     * Share of the largest nearest-neighbour residuals left out of e_avg when
     * deciding a match. The hull around a joint changes shape as the parts turn,
     * so a few points of a truly rigid part always sit far from their partners;
     * 0 gives the plain mean of thesis eq. 3.3.
     */
    public double matchTrim() {
        return matchTrim;
    }

    public int icpIterations() {
        return icpIterations;
    }

    /** Deepest subdivision of the linear cluster tree (Algorithm 3.2). */
    public int maxTreeDepth() {
        return maxTreeDepth;
    }

    /** Number of closest point pairs averaged into a joint (thesis 3.4, Fig. 3.4 uses 4). */
    public int jointNeighbours() {
        return jointNeighbours;
    }

    /** Two parts are neighbours when points of both lie within this distance, px; auto: the grow radius. */
    public double adjacencyRadius(double resolution) {
        return isAuto(adjacencyRadius) ? growRadius(resolution) : adjacencyRadius;
    }

    /** Seed for every random choice, so that runs are reproducible. */
    public long seed() {
        return seed;
    }

    /** The parameters with auto values resolved, one "key=value" per entry. */
    public String describe(double resolution) {
        return String.format(Locale.ROOT,
                "resolution=%.3f grow_radius=%.3f noise_keep=%.3f match_threshold=%.3f match_trim=%.2f "
                        + "icp_iterations=%d max_depth=%d joint_neighbours=%d adjacency=%.3f seed=%d",
                resolution, growRadius(resolution), noiseKeepFraction, matchThreshold(resolution),
                matchTrim, icpIterations, maxTreeDepth, jointNeighbours, adjacencyRadius(resolution), seed);
    }

    private static boolean isAuto(double v) {
        return Double.isNaN(v);
    }

    /** Mutable builder; every setter validates its argument. */
    public static final class Builder {
        private double noiseKeepFraction = 0.05;
        private double growRadius = AUTO;
        private int minPoints = 10;
        private double matchThreshold = AUTO;
        private double matchNoiseFactor = 3.0;
        private double matchTrim = 0.1;
        private int icpIterations = 50;
        private int maxTreeDepth = 10;
        private int jointNeighbours = 4;
        private double adjacencyRadius = AUTO;
        private long seed = 1L;

        private Builder() {
        }

        public Builder noiseKeepFraction(double v) {
            if (!(v >= 0 && v <= 1)) {
                throw new IllegalArgumentException("noise keep fraction must be in [0, 1]: " + v);
            }
            noiseKeepFraction = v;
            return this;
        }

        public Builder growRadius(double v) {
            growRadius = positiveOrAuto("grow radius", v);
            return this;
        }

        public Builder minPoints(int v) {
            if (v < 3) {
                throw new IllegalArgumentException("min points must be at least 3: " + v);
            }
            minPoints = v;
            return this;
        }

        public Builder matchThreshold(double v) {
            matchThreshold = positiveOrAuto("match threshold", v);
            return this;
        }

        public Builder matchNoiseFactor(double v) {
            if (!(v > 0)) {
                throw new IllegalArgumentException("match noise factor must be positive: " + v);
            }
            matchNoiseFactor = v;
            return this;
        }

        public Builder matchTrim(double v) {
            if (!(v >= 0 && v < 0.5)) {
                throw new IllegalArgumentException("match trim must be in [0, 0.5): " + v);
            }
            matchTrim = v;
            return this;
        }

        public Builder icpIterations(int v) {
            if (v < 1) {
                throw new IllegalArgumentException("ICP iterations must be at least 1: " + v);
            }
            icpIterations = v;
            return this;
        }

        public Builder maxTreeDepth(int v) {
            if (v < 0 || v > 30) {
                throw new IllegalArgumentException("max tree depth must be in [0, 30]: " + v);
            }
            maxTreeDepth = v;
            return this;
        }

        public Builder jointNeighbours(int v) {
            if (v < 1) {
                throw new IllegalArgumentException("joint neighbours must be at least 1: " + v);
            }
            jointNeighbours = v;
            return this;
        }

        public Builder adjacencyRadius(double v) {
            adjacencyRadius = positiveOrAuto("adjacency radius", v);
            return this;
        }

        public Builder seed(long v) {
            seed = v;
            return this;
        }

        public SegmentationOptions build() {
            return new SegmentationOptions(this);
        }

        private static double positiveOrAuto(String name, double v) {
            if (!Double.isNaN(v) && !(v > 0)) {
                throw new IllegalArgumentException(name + " must be positive or auto: " + v);
            }
            return v;
        }
    }
}
