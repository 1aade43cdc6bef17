package org.rigidparts.cli;

import java.util.Arrays;
import java.util.HashSet;
import java.util.Locale;
import java.util.Set;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.core.SegmentationOptionsBuilder;

/** The parameter flags shared by segment and evaluate; each maps to one field of {@link SegmentationOptions}. */
final class OptionFlags {
    static final Set<String> NAMES = new HashSet<>(Arrays.asList("seed", "grow-radius", "noise-keep",
            "min-points", "match-threshold", "match-noise-factor", "match-trim", "icp-iterations", "max-depth",
            "joint-neighbours", "adjacency-radius", "normal-neighbours", "normal-radius", "feature-neighbours",
            "feature-radius", "layout", "bins", "distance", "unique", "orient-normals", "ransac-overlap",
            "ransac-confidence", "ransac-iterations", "joint-overlap", "min-weight", "rotation", "min-part",
            "largest-only", "erode", "refine", "patches", "working-points", "thesis", "time-limit"));

    static final String HELP = String.join("\n",
            "Parameters (see docs/parameters.md; distances in px, 'auto' derives them from the resolution):",
            "  --seed N                 random seed (default 1)",
            "  --time-limit S           stop the feature search after S seconds with the result so far,",
            "                           flagged \"stopped at the time limit\"; 0 = none (segment: 30, evaluate: 0)",
            "  --grow-radius D|auto     region-growing link distance (auto: 2 x resolution)",
            "  --noise-keep F           keep clusters with at least F x the largest's points (default 0.05)",
            "  --min-points N           fewest points per pose (default 10)",
            "  --match-threshold E|auto largest e_avg, px^2, for two clusters to match",
            "  --match-noise-factor K   auto match threshold = K x sampling noise floor (default 3)",
            "  --match-trim F           share of largest residuals left out of e_avg (default 0.1; 0 = thesis)",
            "  --icp-iterations N       ICP rounds per registration (default 50)",
            "  --max-depth N            deepest cluster-tree level (default 10)",
            "  --joint-neighbours N     closest point pairs averaged into a joint (default 4)",
            "  --adjacency-radius D|auto parts closer than D are neighbours (auto: the grow radius)",
            "Feature-based method (r = resolution, g = radius of gyration of the object):",
            "  --normal-radius D|auto   normal neighbourhood radius (auto: max(1.6 r, 0.06 g))",
            "  --normal-neighbours N|all most neighbours for a normal (thesis NN; default all in the radius)",
            "  --feature-radius D|auto  FPFH neighbourhood radius (auto: max(3 r, 0.13 g))",
            "  --feature-neighbours N|all most neighbours for a histogram (thesis FN; default all in the radius)",
            "  --layout joint|separate  histogram layout (default joint: 5 x 5 bins of phi and theta)",
            "  --bins Q                 intervals per feature (default 11 separate, 5 joint)",
            "  --distance chi2|L2|KL    histogram distance for matching (default chi2)",
            "  --unique true|false      match only the unique histograms, mean +- sigma (default false)",
            "  --orient-normals true|false  flip normals globally by propagation (default false)",
            "  --ransac-overlap D|auto  closest-point distance for RANSAC overlap (auto: 0.5 r + 1)",
            "  --ransac-confidence P    probability of one all-inlier sample (default 0.99)",
            "  --ransac-iterations N    most RANSAC iterations (default 5000)",
            "  --joint-overlap D|auto   closest-point distance for joint rotation (auto: 0.5 r + 1)",
            "  --min-weight W           minimum joint weight of a point (default 0.3)",
            "  --rotation overlap|full|greedy  linked-part search: largest overlap over pivots and angles",
            "                           (default), or the thesis's weighted error over the full circle or greedy",
            "  --min-part F             smallest part, as a share of a pose's points (default 0.02)",
            "  --largest-only true|false  keep only the largest overlapping cluster, as the thesis (default false)",
            "  --erode true|false       leave a new part's points next to the rest of its cluster unassigned",
            "                           (default true)",
            "  --refine true|false      relabel every point by the motion that explains it best, refit and",
            "                           merge parts at the end (default true)",
            "  --patches true|false     add motion hypotheses from aligned hull patches to RANSAC's",
            "                           (default true)",
            "  --working-points N|all   thin each pose to at most N evenly spread points for the feature",
            "                           search, then label every point (default 1000)",
            "  --thesis true            the thesis's own choices: largest cluster, no erosion, greedy rotation,",
            "                           no patch hypotheses, no refinement, all points");

    private OptionFlags() {
    }

    static Set<String> with(String... more) {
        Set<String> s = new HashSet<>(NAMES);
        s.addAll(Arrays.asList(more));
        return s;
    }

    static SegmentationOptions parse(Args a) {
        SegmentationOptionsBuilder b = SegmentationOptions.builder();
        try {
            if (a.options.containsKey("thesis") && bool(a, "thesis")) {
                b = b.build().thesisFeatureChoices();
            }
            b.seed(a.getLong("seed", 1L));
            if (a.options.containsKey("time-limit")) {
                b.timeLimitSeconds(number(a, "time-limit"));
            }
            if (a.options.containsKey("grow-radius")) {
                b.growRadius(autoOr(a, "grow-radius"));
            }
            if (a.options.containsKey("noise-keep")) {
                b.noiseKeepFraction(number(a, "noise-keep"));
            }
            if (a.options.containsKey("min-points")) {
                b.minPoints((int) a.getLong("min-points", 10));
            }
            if (a.options.containsKey("match-threshold")) {
                b.matchThreshold(autoOr(a, "match-threshold"));
            }
            if (a.options.containsKey("match-noise-factor")) {
                b.matchNoiseFactor(number(a, "match-noise-factor"));
            }
            if (a.options.containsKey("match-trim")) {
                b.matchTrim(number(a, "match-trim"));
            }
            if (a.options.containsKey("icp-iterations")) {
                b.icpIterations((int) a.getLong("icp-iterations", 50));
            }
            if (a.options.containsKey("max-depth")) {
                b.maxTreeDepth((int) a.getLong("max-depth", 10));
            }
            if (a.options.containsKey("joint-neighbours")) {
                b.jointNeighbours((int) a.getLong("joint-neighbours", 4));
            }
            if (a.options.containsKey("adjacency-radius")) {
                b.adjacencyRadius(autoOr(a, "adjacency-radius"));
            }
            if (a.options.containsKey("normal-neighbours")) {
                b.normalNeighbours(countOrAll(a, "normal-neighbours"));
            }
            if (a.options.containsKey("normal-radius")) {
                b.normalRadius(autoOr(a, "normal-radius"));
            }
            if (a.options.containsKey("feature-neighbours")) {
                b.featureNeighbours(countOrAll(a, "feature-neighbours"));
            }
            if (a.options.containsKey("feature-radius")) {
                b.featureRadius(autoOr(a, "feature-radius"));
            }
            if (a.options.containsKey("layout")) {
                b.histogramLayout(a.get("layout", ""));
            }
            if (a.options.containsKey("bins")) {
                b.histogramBins((int) a.getLong("bins", 0));
            }
            if (a.options.containsKey("distance")) {
                b.histogramDistance(a.get("distance", ""));
            }
            if (a.options.containsKey("unique")) {
                b.uniqueHistograms(bool(a, "unique"));
            }
            if (a.options.containsKey("orient-normals")) {
                b.orientNormals(bool(a, "orient-normals"));
            }
            if (a.options.containsKey("ransac-overlap")) {
                b.ransacOverlap(autoOr(a, "ransac-overlap"));
            }
            if (a.options.containsKey("ransac-confidence")) {
                b.ransacConfidence(number(a, "ransac-confidence"));
            }
            if (a.options.containsKey("ransac-iterations")) {
                b.ransacMaxIterations((int) a.getLong("ransac-iterations", 5000));
            }
            if (a.options.containsKey("joint-overlap")) {
                b.jointOverlap(autoOr(a, "joint-overlap"));
            }
            if (a.options.containsKey("min-weight")) {
                b.minJointWeight(number(a, "min-weight"));
            }
            if (a.options.containsKey("rotation")) {
                b.jointSearch(a.get("rotation", ""));
            }
            if (a.options.containsKey("min-part")) {
                b.minPartFraction(number(a, "min-part"));
            }
            if (a.options.containsKey("largest-only")) {
                b.largestOverlapOnly(bool(a, "largest-only"));
            }
            if (a.options.containsKey("erode")) {
                b.erodeOverlaps(bool(a, "erode"));
            }
            if (a.options.containsKey("refine")) {
                b.refine(bool(a, "refine"));
            }
            if (a.options.containsKey("patches")) {
                b.patchHypotheses(bool(a, "patches"));
            }
            if (a.options.containsKey("working-points")) {
                String v = a.get("working-points", "all");
                b.workingPoints(v.equalsIgnoreCase("all") ? 0 : (int) a.getLong("working-points", 0));
            }
        } catch (IllegalArgumentException e) {
            throw new Args.UsageException(capitalize(e.getMessage()) + ".");
        }
        return b.build();
    }

    private static int countOrAll(Args a, String key) {
        String v = a.get(key, "all");
        return v.equalsIgnoreCase("all") ? Integer.MAX_VALUE : (int) a.getLong(key, 0);
    }

    private static boolean bool(Args a, String key) {
        String v = a.get(key, "");
        if (v.equalsIgnoreCase("true") || v.equalsIgnoreCase("yes")) {
            return true;
        }
        if (v.equalsIgnoreCase("false") || v.equalsIgnoreCase("no")) {
            return false;
        }
        throw new Args.UsageException("--" + key + " must be true or false, not \"" + v + "\".");
    }

    private static double autoOr(Args a, String key) {
        String v = a.get(key, "auto");
        return v.equalsIgnoreCase("auto") ? SegmentationOptions.AUTO : number(a, key);
    }

    private static double number(Args a, String key) {
        String v = a.get(key, "");
        try {
            return Double.parseDouble(v);
        } catch (NumberFormatException e) {
            throw new Args.UsageException("--" + key + " must be a number, not \"" + v + "\".");
        }
    }

    private static String capitalize(String s) {
        return s.isEmpty() ? s : s.substring(0, 1).toUpperCase(Locale.ROOT) + s.substring(1);
    }
}
