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
    private final int normalNeighbours;
    private final double normalRadius;
    private final int featureNeighbours;
    private final double featureRadius;
    private final String histogramLayout;
    private final int histogramBins;
    private final String histogramDistance;
    private final boolean uniqueHistograms;
    private final boolean orientNormals;
    private final double ransacOverlap;
    private final double ransacConfidence;
    private final int ransacMaxIterations;
    private final double jointOverlap;
    private final double minJointWeight;
    private final String jointSearch;
    private final double minPartFraction;
    private final boolean largestOverlapOnly;
    private final boolean erodeOverlaps;
    private final boolean refine;
    private final boolean patchHypotheses;
    private final int workingPoints;
    private final int threads;
    private final double timeLimitSeconds;

    SegmentationOptions(SegmentationOptionsBuilder b) {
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
        this.normalNeighbours = b.normalNeighbours;
        this.normalRadius = b.normalRadius;
        this.featureNeighbours = b.featureNeighbours;
        this.featureRadius = b.featureRadius;
        this.histogramLayout = b.histogramLayout;
        this.histogramBins = b.histogramBins;
        this.histogramDistance = b.histogramDistance;
        this.uniqueHistograms = b.uniqueHistograms;
        this.orientNormals = b.orientNormals;
        this.ransacOverlap = b.ransacOverlap;
        this.ransacConfidence = b.ransacConfidence;
        this.ransacMaxIterations = b.ransacMaxIterations;
        this.jointOverlap = b.jointOverlap;
        this.minJointWeight = b.minJointWeight;
        this.jointSearch = b.jointSearch;
        this.minPartFraction = b.minPartFraction;
        this.largestOverlapOnly = b.largestOverlapOnly;
        this.erodeOverlaps = b.erodeOverlaps;
        this.refine = b.refine;
        this.patchHypotheses = b.patchHypotheses;
        this.workingPoints = b.workingPoints;
        this.threads = b.threads;
        this.timeLimitSeconds = b.timeLimitSeconds;
    }

    public static SegmentationOptions defaults() {
        return builder().build();
    }

    public static SegmentationOptionsBuilder builder() {
        return new SegmentationOptionsBuilder();
    }

    public SegmentationOptionsBuilder toBuilder() {
        SegmentationOptionsBuilder b = new SegmentationOptionsBuilder();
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
        b.normalNeighbours = normalNeighbours;
        b.normalRadius = normalRadius;
        b.featureNeighbours = featureNeighbours;
        b.featureRadius = featureRadius;
        b.histogramLayout = histogramLayout;
        b.histogramBins = histogramBins;
        b.histogramDistance = histogramDistance;
        b.uniqueHistograms = uniqueHistograms;
        b.orientNormals = orientNormals;
        b.ransacOverlap = ransacOverlap;
        b.ransacConfidence = ransacConfidence;
        b.ransacMaxIterations = ransacMaxIterations;
        b.jointOverlap = jointOverlap;
        b.minJointWeight = minJointWeight;
        b.jointSearch = jointSearch;
        b.minPartFraction = minPartFraction;
        b.largestOverlapOnly = largestOverlapOnly;
        b.erodeOverlaps = erodeOverlaps;
        b.refine = refine;
        b.patchHypotheses = patchHypotheses;
        b.workingPoints = workingPoints;
        b.threads = threads;
        b.timeLimitSeconds = timeLimitSeconds;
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

    // ---- feature-based pipeline (thesis chapter 4); g is the object's radius of gyration ----

    /** Most neighbours for a normal (thesis NN); {@code Integer.MAX_VALUE}: all within the radius. */
    public int normalNeighbours() {
        return normalNeighbours;
    }

    /** Normal neighbourhood radius, px; auto: max(1.6 r, 0.06 g), so a tracing has a neighbour on each side. */
    public double normalRadius(double resolution, double scale) {
        return isAuto(normalRadius) ? Math.max(1.6 * resolution, 0.06 * scale) : normalRadius;
    }

    /**
     * The normal neighbourhood's radius bound, px: with a neighbour count set and
     * the radius left at auto, the count alone decides (the thesis's NN), so
     * there is no bound (infinity); otherwise {@link #normalRadius}.
     */
    public double normalSearchRadius(double resolution, double scale) {
        return normalNeighbours != Integer.MAX_VALUE && isAuto(normalRadius) ? Double.POSITIVE_INFINITY
                : normalRadius(resolution, scale);
    }

    /** As {@link #normalSearchRadius} for the feature neighbourhood (the thesis's FN). */
    public double featureSearchRadius(double resolution, double scale) {
        return featureNeighbours != Integer.MAX_VALUE && isAuto(featureRadius) ? Double.POSITIVE_INFINITY
                : featureRadius(resolution, scale);
    }

    /** Most neighbours for a feature histogram (thesis FN); {@code Integer.MAX_VALUE}: all within the radius. */
    public int featureNeighbours() {
        return featureNeighbours;
    }

    /** Feature neighbourhood radius, px; auto: max(3 r, 0.13 g), about the width of a limb. */
    public double featureRadius(double resolution, double scale) {
        return isAuto(featureRadius) ? Math.max(3.0 * resolution, 0.13 * scale) : featureRadius;
    }

    /** "joint" (q^2 bins, thesis eq. 4.7) or "separate" (q bins per feature, as in PCL). */
    public String histogramLayout() {
        return histogramLayout;
    }

    /** Intervals q per feature; 0 = auto: 11 for the separate layout, 5 for the joint one. */
    public int histogramBins() {
        if (histogramBins > 0) {
            return histogramBins;
        }
        return "joint".equals(histogramLayout) ? 5 : 11;
    }

    /** "L2", "chi2" or "KL" (thesis eq. 4.9-4.11). */
    public String histogramDistance() {
        return histogramDistance;
    }

    /** Match only the "unique" histograms outside mean +- sigma (thesis 4.1.3); the thesis used all in 2D. */
    public boolean uniqueHistograms() {
        return uniqueHistograms;
    }

    /** Flip normals globally by propagation (thesis 4.1.1); the thesis skipped it in 2D (4.2.4). */
    public boolean orientNormals() {
        return orientNormals;
    }

    /**
     * Closest-point distance under which a moved point overlaps the other pose,
     * for RANSAC (thesis tau RANSAC), px; auto: 0.5 r + 1: half the spacing plus the
     * pixel rounding of both poses.
     */
    public double ransacOverlap(double resolution) {
        return isAuto(ransacOverlap) ? 0.5 * resolution + 1.0 : ransacOverlap;
    }

    /** Probability p that RANSAC draws one all-inlier sample: N = log(1-p) / log(1-w^2). */
    public double ransacConfidence() {
        return ransacConfidence;
    }

    public int ransacMaxIterations() {
        return ransacMaxIterations;
    }

    /**
     * Closest-point distance for joint rotation (thesis tau JR), px; auto: as for
     * RANSAC, 0.5 r + 1. The thesis needed it looser (6-7 px against 3) because
     * it rotated about an inexact joint; our pivot search removes that error.
     */
    public double jointOverlap(double resolution) {
        return isAuto(jointOverlap) ? 0.5 * resolution + 1.0 : jointOverlap;
    }

    /** Minimum joint weight W (thesis eq. 4.13, 4.14); points weighted less do not count. */
    public double minJointWeight() {
        return minJointWeight;
    }

    /**
     * How a linked part's motion is searched: "overlap" (default: pivot and
     * angle that give the largest overlapping cluster), "full" (the thesis's
     * weighted error, eq. 4.14, over the whole circle, coarse to fine) or
     * "greedy" (the thesis's descent from the principal-axis guess, 4.3.4).
     */
    public String jointSearch() {
        return jointSearch;
    }

    /** A part or cluster needs at least this share of a pose's points (and 5 points) to count. */
    public double minPartFraction() {
        return minPartFraction;
    }

    /**
     * Keep only the largest overlapping cluster as a part, as the thesis does
     * (4.2.5, 4.2.7); by default every overlapping cluster of a part's size counts.
     */
    public boolean largestOverlapOnly() {
        return largestOverlapOnly;
    }

    /** Leave the points of a new part that lie next to the rest of its cluster unassigned (our addition). */
    public boolean erodeOverlaps() {
        return erodeOverlaps;
    }

    /**
     * Refine the parts found as a whole (our addition): relabel every point by
     * the motion that explains it best, refit motions, merge parts that move
     * alike; see {@code GlobalRefinement}.
     */
    public boolean refine() {
        return refine;
    }

    /**
     * Add motion hypotheses from aligned hull patches to RANSAC's (our
     * addition; see {@code PatchAlignment}), so that the largest rigid part
     * does not hang on descriptor matches alone.
     */
    public boolean patchHypotheses() {
        return patchHypotheses;
    }

    /**
     * Most points per pose that the feature method works on (0: all). A
     * denser pose is thinned to an evenly spread subset first, and every
     * point takes the label of its nearest working point at the end, so the
     * cost of the search stays the same however dense the hull is drawn.
     */
    public int workingPoints() {
        return workingPoints;
    }

    /**
     * Threads one segmentation may use (default 1): the feature method runs
     * its discoveries from RANSAC's runners-up side by side. The result does
     * not depend on it. Batches run one file per thread instead.
     */
    public int threads() {
        return threads;
    }

    /**
     * Seconds after which the feature method stops searching and returns the
     * segmentation it has, flagged (see Segmentation#stoppedAtTimeLimit); 0,
     * the default, for no limit. A limit makes a result depend on the
     * machine's speed whenever it is reached.
     */
    public double timeLimitSeconds() {
        return timeLimitSeconds;
    }

    /**
     * The time limit of the CLI's {@code segment} and of the plugin when none
     * is given, seconds (the library's own default is none): a bound a
     * folder of images can count on, three times the slowest pair of the
     * generated benchmark on the machine of docs/benchmarks.md.
     */
    public static final double BATCH_TIME_LIMIT = 30;

    /**
     * The thesis's own choices for the feature method (chapter 4): largest
     * overlapping cluster only, no erosion, greedy joint rotation about the
     * contact estimates. Thresholds stay derived from the data.
     */
    public SegmentationOptionsBuilder thesisFeatureChoices() {
        return toBuilder().largestOverlapOnly(true).erodeOverlaps(false).refine(false)
                .patchHypotheses(false).jointSearch("greedy").workingPoints(0);
    }

    /** Default of {@link #workingPoints()}. */
    public static final int DEFAULT_WORKING_POINTS = 1000;
    /** Fewer working points than this would leave small parts with a handful of points. */
    public static final int MIN_WORKING_POINTS = 100;

    /** Fewest points of a meaningful part in a pose of {@code n} object points. */
    public int minPartPoints(int n) {
        return Math.max(5, (int) Math.ceil(minPartFraction * n));
    }

    /** The parameters with auto values resolved, one "key=value" per entry. */
    public String describe(double resolution, double scale) {
        return String.format(Locale.ROOT,
                "resolution=%.3f scale=%.1f grow_radius=%.3f noise_keep=%.3f seed=%d%n"
                        + "  linear: match_threshold=%.3f match_trim=%.2f icp_iterations=%d max_depth=%d "
                        + "joint_neighbours=%d adjacency=%.3f%n"
                        + "  feature: normal_radius=%.2f normal_neighbours=%s feature_radius=%.2f "
                        + "feature_neighbours=%s layout=%s bins=%d distance=%s unique=%b orient=%b "
                        + "ransac_overlap=%.2f ransac_confidence=%.3f ransac_max=%d joint_overlap=%.2f "
                        + "min_weight=%.2f rotation=%s min_part=%.3f largest_only=%b erode=%b refine=%b patches=%b working_points=%s time_limit=%s",
                resolution, scale, growRadius(resolution), noiseKeepFraction, seed, matchThreshold(resolution),
                matchTrim, icpIterations, maxTreeDepth, jointNeighbours, adjacencyRadius(resolution),
                normalRadius(resolution, scale), count(normalNeighbours), featureRadius(resolution, scale),
                count(featureNeighbours), histogramLayout, histogramBins(), histogramDistance, uniqueHistograms,
                orientNormals, ransacOverlap(resolution), ransacConfidence, ransacMaxIterations,
                jointOverlap(resolution), minJointWeight, jointSearch, minPartFraction, largestOverlapOnly,
                erodeOverlaps, refine, patchHypotheses, workingPoints == 0 ? "all" : String.valueOf(workingPoints),
                timeLimitSeconds == 0 ? "none" : String.format(Locale.ROOT, "%gs", timeLimitSeconds));
    }

    private static String count(int k) {
        return k == Integer.MAX_VALUE ? "all" : Integer.toString(k);
    }

    private static boolean isAuto(double v) {
        return Double.isNaN(v);
    }
}
