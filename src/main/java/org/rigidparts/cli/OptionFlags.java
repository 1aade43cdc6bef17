package org.rigidparts.cli;

import java.util.Arrays;
import java.util.HashSet;
import java.util.Locale;
import java.util.Set;
import org.rigidparts.core.SegmentationOptions;

/** The parameter flags shared by segment and evaluate; each maps to one field of {@link SegmentationOptions}. */
final class OptionFlags {
    static final Set<String> NAMES = new HashSet<>(Arrays.asList("seed", "grow-radius", "noise-keep",
            "min-points", "match-threshold", "match-noise-factor", "match-trim", "icp-iterations", "max-depth",
            "joint-neighbours", "adjacency-radius"));

    static final String HELP = String.join("\n",
            "Parameters (see docs/parameters.md; distances in px, 'auto' derives them from the resolution):",
            "  --seed N                 random seed (default 1)",
            "  --grow-radius D|auto     region-growing link distance (auto: 2 x resolution)",
            "  --noise-keep F           keep clusters with at least F x the largest's points (default 0.05)",
            "  --min-points N           fewest points per pose (default 10)",
            "  --match-threshold E|auto largest e_avg, px^2, for two clusters to match",
            "  --match-noise-factor K   auto match threshold = K x sampling noise floor (default 3)",
            "  --match-trim F           share of largest residuals left out of e_avg (default 0.1; 0 = thesis)",
            "  --icp-iterations N       ICP rounds per registration (default 50)",
            "  --max-depth N            deepest cluster-tree level (default 10)",
            "  --joint-neighbours N     closest point pairs averaged into a joint (default 4)",
            "  --adjacency-radius D|auto parts closer than D are neighbours (auto: the grow radius)");

    private OptionFlags() {
    }

    static Set<String> with(String... more) {
        Set<String> s = new HashSet<>(NAMES);
        s.addAll(Arrays.asList(more));
        return s;
    }

    static SegmentationOptions parse(Args a) {
        SegmentationOptions.Builder b = SegmentationOptions.builder();
        try {
            b.seed(a.getLong("seed", 1L));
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
        } catch (IllegalArgumentException e) {
            throw new Args.UsageException(capitalize(e.getMessage()) + ".");
        }
        return b.build();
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
