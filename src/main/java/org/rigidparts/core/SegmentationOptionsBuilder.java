package org.rigidparts.core;

import static org.rigidparts.core.SegmentationOptions.AUTO;
import static org.rigidparts.core.SegmentationOptions.DEFAULT_WORKING_POINTS;
import static org.rigidparts.core.SegmentationOptions.MIN_WORKING_POINTS;

import java.util.Locale;

/**
 * The builder of {@link SegmentationOptions}: mutable, and every setter
 * validates its argument, so that a bad value fails where it is set.
 */
public final class SegmentationOptionsBuilder {
    double noiseKeepFraction = 0.05;
    double growRadius = AUTO;
    int minPoints = 10;
    double matchThreshold = AUTO;
    double matchNoiseFactor = 3.0;
    double matchTrim = 0.1;
    int icpIterations = 50;
    int maxTreeDepth = 10;
    int jointNeighbours = 4;
    double adjacencyRadius = AUTO;
    long seed = 1L;
    int normalNeighbours = Integer.MAX_VALUE;
    double normalRadius = AUTO;
    int featureNeighbours = Integer.MAX_VALUE;
    double featureRadius = AUTO;
    String histogramLayout = "joint";
    int histogramBins = 0;
    String histogramDistance = "chi2";
    boolean uniqueHistograms = false;
    boolean orientNormals = false;
    double ransacOverlap = AUTO;
    double ransacConfidence = 0.99;
    int ransacMaxIterations = 5000;
    double jointOverlap = AUTO;
    double minJointWeight = 0.3;
    String jointSearch = "overlap";
    double minPartFraction = 0.02;
    boolean largestOverlapOnly = false;
    boolean erodeOverlaps = true;
    boolean refine = true;
    boolean patchHypotheses = true;
    int workingPoints = DEFAULT_WORKING_POINTS;
    int threads = 1;
    double timeLimitSeconds = 0;

    SegmentationOptionsBuilder() {
    }

    /** @param v seconds, 0 for no limit */
    public SegmentationOptionsBuilder timeLimitSeconds(double v) {
        if (!(v >= 0) || Double.isInfinite(v)) {
            throw new IllegalArgumentException("the time limit must be a number of seconds, 0 for none: " + v);
        }
        timeLimitSeconds = v;
        return this;
    }

    public SegmentationOptionsBuilder largestOverlapOnly(boolean v) {
        largestOverlapOnly = v;
        return this;
    }

    public SegmentationOptionsBuilder erodeOverlaps(boolean v) {
        erodeOverlaps = v;
        return this;
    }

    public SegmentationOptionsBuilder refine(boolean v) {
        refine = v;
        return this;
    }

    public SegmentationOptionsBuilder patchHypotheses(boolean v) {
        patchHypotheses = v;
        return this;
    }

    public SegmentationOptionsBuilder threads(int v) {
        threads = atLeastOne("threads", v);
        return this;
    }

    /** @param v most working points per pose, 0 for all */
    public SegmentationOptionsBuilder workingPoints(int v) {
        if (v < 0 || (v > 0 && v < MIN_WORKING_POINTS)) {
            throw new IllegalArgumentException("working points must be 0 (all) or at least "
                    + MIN_WORKING_POINTS + ": " + v);
        }
        workingPoints = v;
        return this;
    }

    public SegmentationOptionsBuilder normalNeighbours(int v) {
        normalNeighbours = atLeastOne("normal neighbours", v);
        return this;
    }

    public SegmentationOptionsBuilder normalRadius(double v) {
        normalRadius = positiveOrAuto("normal radius", v);
        return this;
    }

    public SegmentationOptionsBuilder featureNeighbours(int v) {
        featureNeighbours = atLeastOne("feature neighbours", v);
        return this;
    }

    public SegmentationOptionsBuilder featureRadius(double v) {
        featureRadius = positiveOrAuto("feature radius", v);
        return this;
    }

    public SegmentationOptionsBuilder histogramLayout(String v) {
        String l = v.toLowerCase(Locale.ROOT);
        if (!l.equals("joint") && !l.equals("separate")) {
            throw new IllegalArgumentException("histogram layout must be joint or separate: " + v);
        }
        histogramLayout = l;
        return this;
    }

    public SegmentationOptionsBuilder histogramBins(int v) {
        if (v < 0 || v > 64) {
            throw new IllegalArgumentException("histogram bins must be in [0, 64] (0 = auto): " + v);
        }
        histogramBins = v;
        return this;
    }

    public SegmentationOptionsBuilder histogramDistance(String v) {
        String d = v.toUpperCase(Locale.ROOT).replace("-", "").replace("_", "");
        switch (d) {
            case "L2":
            case "EUCLIDEAN":
                histogramDistance = "L2";
                break;
            case "CHI2":
            case "CHISQUARE":
                histogramDistance = "chi2";
                break;
            case "KL":
            case "KULLBACKLEIBLER":
                histogramDistance = "KL";
                break;
            default:
                throw new IllegalArgumentException("histogram distance must be L2, chi2 or KL: " + v);
        }
        return this;
    }

    public SegmentationOptionsBuilder uniqueHistograms(boolean v) {
        uniqueHistograms = v;
        return this;
    }

    public SegmentationOptionsBuilder orientNormals(boolean v) {
        orientNormals = v;
        return this;
    }

    public SegmentationOptionsBuilder ransacOverlap(double v) {
        ransacOverlap = positiveOrAuto("RANSAC overlap", v);
        return this;
    }

    public SegmentationOptionsBuilder ransacConfidence(double v) {
        if (!(v > 0 && v < 1)) {
            throw new IllegalArgumentException("RANSAC confidence must be in (0, 1): " + v);
        }
        ransacConfidence = v;
        return this;
    }

    public SegmentationOptionsBuilder ransacMaxIterations(int v) {
        ransacMaxIterations = atLeastOne("RANSAC iterations", v);
        return this;
    }

    public SegmentationOptionsBuilder jointOverlap(double v) {
        jointOverlap = positiveOrAuto("joint overlap", v);
        return this;
    }

    public SegmentationOptionsBuilder minJointWeight(double v) {
        if (!(v >= 0 && v < 1)) {
            throw new IllegalArgumentException("min joint weight must be in [0, 1): " + v);
        }
        minJointWeight = v;
        return this;
    }

    public SegmentationOptionsBuilder jointSearch(String v) {
        String m = v.toLowerCase(Locale.ROOT);
        if (!m.equals("overlap") && !m.equals("full") && !m.equals("greedy")) {
            throw new IllegalArgumentException("joint search must be overlap, full or greedy: " + v);
        }
        jointSearch = m;
        return this;
    }

    public SegmentationOptionsBuilder minPartFraction(double v) {
        if (!(v > 0 && v < 0.5)) {
            throw new IllegalArgumentException("min part fraction must be in (0, 0.5): " + v);
        }
        minPartFraction = v;
        return this;
    }

    private static int atLeastOne(String name, int v) {
        if (v < 1) {
            throw new IllegalArgumentException(name + " must be at least 1: " + v);
        }
        return v;
    }

    public SegmentationOptionsBuilder noiseKeepFraction(double v) {
        if (!(v >= 0 && v <= 1)) {
            throw new IllegalArgumentException("noise keep fraction must be in [0, 1]: " + v);
        }
        noiseKeepFraction = v;
        return this;
    }

    public SegmentationOptionsBuilder growRadius(double v) {
        growRadius = positiveOrAuto("grow radius", v);
        return this;
    }

    public SegmentationOptionsBuilder minPoints(int v) {
        if (v < 3) {
            throw new IllegalArgumentException("min points must be at least 3: " + v);
        }
        minPoints = v;
        return this;
    }

    public SegmentationOptionsBuilder matchThreshold(double v) {
        matchThreshold = positiveOrAuto("match threshold", v);
        return this;
    }

    public SegmentationOptionsBuilder matchNoiseFactor(double v) {
        if (!(v > 0)) {
            throw new IllegalArgumentException("match noise factor must be positive: " + v);
        }
        matchNoiseFactor = v;
        return this;
    }

    public SegmentationOptionsBuilder matchTrim(double v) {
        if (!(v >= 0 && v < 0.5)) {
            throw new IllegalArgumentException("match trim must be in [0, 0.5): " + v);
        }
        matchTrim = v;
        return this;
    }

    public SegmentationOptionsBuilder icpIterations(int v) {
        if (v < 1) {
            throw new IllegalArgumentException("ICP iterations must be at least 1: " + v);
        }
        icpIterations = v;
        return this;
    }

    public SegmentationOptionsBuilder maxTreeDepth(int v) {
        if (v < 0 || v > 30) {
            throw new IllegalArgumentException("max tree depth must be in [0, 30]: " + v);
        }
        maxTreeDepth = v;
        return this;
    }

    public SegmentationOptionsBuilder jointNeighbours(int v) {
        if (v < 1) {
            throw new IllegalArgumentException("joint neighbours must be at least 1: " + v);
        }
        jointNeighbours = v;
        return this;
    }

    public SegmentationOptionsBuilder adjacencyRadius(double v) {
        adjacencyRadius = positiveOrAuto("adjacency radius", v);
        return this;
    }

    public SegmentationOptionsBuilder seed(long v) {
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
