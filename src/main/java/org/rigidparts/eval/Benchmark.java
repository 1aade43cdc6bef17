package org.rigidparts.eval;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.rigidparts.Method;
import org.rigidparts.RigidParts;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;

/** Runs a method on cases with ground truth and tabulates the scores; drives the CLI and the regression tests. */
public final class Benchmark {
    public static final String CSV_HEADER =
            "case,method,accuracy,adjusted_rand,predicted_parts,true_parts,joint_error_px,scored_points,excluded_points,"
                    + "resolution,explained,unlinked_sets,reliable,stopped_at_time_limit";

    private Benchmark() {
    }

    public static Score score(String name, PointSet pose1, PointSet pose2, GroundTruth truth, Method method,
            SegmentationOptions options) {
        Segmentation s = RigidParts.segment(pose1, pose2, method, options);
        return Evaluator.evaluate(name, s, truth);
    }

    /** A fixed-width table, one row per case and a summary row. */
    public static String table(String method, List<Score> scores) {
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, "%-28s %-8s %8s %8s %6s %6s %9s%n", "case", "method", "accuracy", "ARI",
                "parts", "true", "joint_px"));
        int right = 0;
        for (Score s : scores) {
            b.append(String.format(Locale.ROOT, "%-28s %-8s %8.3f %8.3f %6d %6d %9s%n", s.name(), method,
                    s.accuracy(), s.adjustedRand(), s.predictedParts(), s.trueParts(), fmt(s.jointError())));
            right += s.isCorrect(0.9) ? 1 : 0;
        }
        b.append(String.format(Locale.ROOT,
                "%d cases; mean accuracy %.3f; median accuracy %.3f; right part count and accuracy >= 0.90: %d%n",
                scores.size(), mean(scores), median(scores), right));
        return b.toString();
    }

    /** The same as {@link #table} as a Markdown table, for docs/benchmarks.md. */
    public static String markdown(String method, List<Score> scores) {
        StringBuilder b = new StringBuilder();
        b.append("| case | method | accuracy | ARI | parts | true parts | joint error (px) |\n");
        b.append("|---|---|---:|---:|---:|---:|---:|\n");
        int right = 0;
        for (Score s : scores) {
            b.append(String.format(Locale.ROOT, "| %s | %s | %.3f | %.3f | %d | %d | %s |%n", s.name(), method,
                    s.accuracy(), s.adjustedRand(), s.predictedParts(), s.trueParts(), fmt(s.jointError())));
            right += s.isCorrect(0.9) ? 1 : 0;
        }
        b.append(String.format(Locale.ROOT,
                "%n%d cases; mean accuracy %.3f; median accuracy %.3f; right (true part count and accuracy >= 0.90): %d%n",
                scores.size(), mean(scores), median(scores), right));
        return b.toString();
    }

    public static void writeCsv(File file, String method, List<Score> scores) throws IOException {
        StringBuilder b = new StringBuilder(CSV_HEADER).append('\n');
        for (Score s : scores) {
            boolean measured = !Double.isNaN(s.explained());
            b.append(String.format(Locale.ROOT, "%s,%s,%.4f,%.4f,%d,%d,%s,%d,%d,%.3f,%s,%s,%s,%s%n", s.name(), method,
                    s.accuracy(), s.adjustedRand(), s.predictedParts(), s.trueParts(), fmt(s.jointError()),
                    s.scoredPoints(), s.excludedPoints(), s.resolution(), share(s.explained()),
                    measured ? String.valueOf(s.unlinkedSets()) : "", measured ? (s.reliable() ? "yes" : "no") : "",
                    s.stoppedAtTimeLimit() ? "yes" : "no"));
        }
        File dir = file.getAbsoluteFile().getParentFile();
        if (dir != null && !dir.isDirectory() && !dir.mkdirs()) {
            throw new IOException("cannot create folder " + dir);
        }
        Files.write(file.toPath(), b.toString().getBytes(StandardCharsets.UTF_8));
    }

    static String share(double v) {
        return Double.isNaN(v) ? "n/a" : String.format(Locale.ROOT, "%.4f", v);
    }

    static String fmt(double v) {
        return Double.isNaN(v) ? "n/a" : String.format(Locale.ROOT, "%.2f", v);
    }

    static double mean(List<Score> scores) {
        double s = 0;
        for (Score x : scores) {
            s += x.accuracy();
        }
        return scores.isEmpty() ? Double.NaN : s / scores.size();
    }

    static double median(List<Score> scores) {
        double[] a = new double[scores.size()];
        for (int i = 0; i < a.length; i++) {
            a[i] = scores.get(i).accuracy();
        }
        Arrays.sort(a);
        int n = a.length;
        return n == 0 ? Double.NaN : (n % 2 == 1 ? a[n / 2] : 0.5 * (a[n / 2 - 1] + a[n / 2]));
    }
}
