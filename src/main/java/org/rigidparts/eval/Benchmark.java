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
import org.rigidparts.core.InputException;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.select.EnergyAudit;
import org.rigidparts.select.EnergySegmentation;
import org.rigidparts.select.FixedProposals;

/** Runs a method on cases with ground truth and tabulates the scores; drives the CLI and the regression tests. */
public final class Benchmark {
    public static final String CSV_HEADER =
            "case,method,accuracy,adjusted_rand,predicted_parts,true_parts,joint_error_px,scored_points,excluded_points,"
                    + "resolution,explained,unlinked_sets,reliable,stopped_at_time_limit,accuracy_all,energy,truth_energy,millis";

    private Benchmark() {
    }

    public static Score score(String name, PointSet pose1, PointSet pose2, GroundTruth truth, Method method,
            SegmentationOptions options) {
        long start = System.nanoTime();
        Segmentation s = RigidParts.segment(pose1, pose2, method, options);
        Score score = Evaluator.evaluate(name, s, truth).withMillis(msSince(start));
        return method == Method.ENERGY ? audited(score, pose1, pose2, options, s, truth) : score;
    }

    /** The score with the energy of the answer and of the truth, where the true motions are known. */
    private static Score audited(Score score, PointSet pose1, PointSet pose2, SegmentationOptions options,
            Segmentation s, GroundTruth truth) {
        List<RigidTransform> motions = truth.motionsByLabel();
        if (motions == null) {
            return score;
        }
        EnergyAudit audit = EnergyAudit.of(pose1, pose2, options, s, truth.labels(1), truth.labels(2), motions);
        return score.withEnergies(audit.found, audit.truth);
    }

    /**
     * The energy method given the true motions as its only proposals (its
     * joint proposals stay on): what the selection makes of perfect motions.
     */
    public static Score scoreWithTrueMotions(String name, PointSet pose1, PointSet pose2, GroundTruth truth,
            SegmentationOptions options) {
        if (!truth.hasMotions()) {
            throw new InputException(name + " has no true motions (a -truth-motions.csv beside it); "
                    + "only generated cases have them.");
        }
        long start = System.nanoTime();
        Segmentation s = EnergySegmentation.run(pose1, pose2, options, ProgressListener.NONE,
                (o1, o2, r, scale, timer) -> new FixedProposals(truth.motions()));
        return audited(Evaluator.evaluate(name, s, truth).withMillis(msSince(start)), pose1, pose2, options, s, truth);
    }

    private static double msSince(long startNanos) {
        return (System.nanoTime() - startNanos) / 1e6;
    }

    /**
     * "time per pair: median M ms, 90th percentile P ms, most X ms", over
     * the timed scores (wall time of the segmentation alone, not of loading
     * or scoring); empty when none was timed.
     */
    public static String timeLine(List<Score> scores) {
        double[] ms = new double[scores.size()];
        int n = 0;
        for (Score s : scores) {
            if (!Double.isNaN(s.millis())) {
                ms[n++] = s.millis();
            }
        }
        if (n == 0) {
            return "";
        }
        Arrays.sort(ms, 0, n);
        return String.format(Locale.ROOT, "time per pair: median %.0f ms, 90th percentile %.0f ms, most %.0f ms%n",
                medianOfSorted(ms, n), ms[(int) Math.ceil(0.9 * n) - 1], ms[n - 1]);
    }

    /**
     * A fixed-width table, one row per case, a summary row, and last the
     * success line (see {@link #successLine}).
     */
    public static String table(String method, List<Score> scores) {
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, "%-28s %-8s %8s %8s %8s %6s %6s %9s%n", "case", "method", "accuracy",
                "all", "ARI", "parts", "true", "joint_px"));
        for (Score s : scores) {
            b.append(String.format(Locale.ROOT, "%-28s %-8s %8.3f %8.3f %8.3f %6d %6d %9s%n", s.name(), method,
                    s.accuracy(), s.accuracyAll(), s.adjustedRand(), s.predictedParts(), s.trueParts(),
                    fmt(s.jointError())));
        }
        b.append(String.format(Locale.ROOT,
                "%d cases; mean accuracy %.3f (%.3f over all points, the joint bands too); median accuracy %.3f%n",
                scores.size(), mean(scores, false), mean(scores, true), median(scores)));
        return b.append(timeLine(scores)).append(auditLine(scores)).append(successLine(scores)).append('\n')
                .toString();
    }

    /**
     * "success K/N (P %)": the pairs with the true part count and an
     * accuracy of at least {@link #RIGHT_ACCURACY}.
     */
    public static String successLine(List<Score> scores) {
        int right = right(scores);
        return String.format(Locale.ROOT, "success %d/%d (%.1f %%)", right, scores.size(),
                scores.isEmpty() ? 0.0 : 100.0 * right / scores.size());
    }

    /** The accuracy a right pair needs beside its true part count. */
    public static final double RIGHT_ACCURACY = 0.9;

    static int right(List<Score> scores) {
        int right = 0;
        for (Score s : scores) {
            right += s.isCorrect(RIGHT_ACCURACY) ? 1 : 0;
        }
        return right;
    }

    /** The same as {@link #table} as a Markdown table, for docs/benchmarks.md. */
    public static String markdown(String method, List<Score> scores) {
        StringBuilder b = new StringBuilder();
        b.append("| case | method | accuracy | all points | ARI | parts | true parts | joint error (px) |\n");
        b.append("|---|---|---:|---:|---:|---:|---:|---:|\n");
        for (Score s : scores) {
            b.append(String.format(Locale.ROOT, "| %s | %s | %.3f | %.3f | %.3f | %d | %d | %s |%n", s.name(), method,
                    s.accuracy(), s.accuracyAll(), s.adjustedRand(), s.predictedParts(), s.trueParts(),
                    fmt(s.jointError())));
        }
        b.append(String.format(Locale.ROOT,
                "%n%d cases; mean accuracy %.3f (%.3f over all points); median accuracy %.3f; %s%n", scores.size(),
                mean(scores, false), mean(scores, true), median(scores), successLine(scores)));
        for (String line : new String[] {timeLine(scores), auditLine(scores)}) {
            if (!line.isEmpty()) {
                b.append('\n').append(line);
            }
        }
        for (int field = 0; field < SPLIT_FIELDS.length; field++) {
            String groups = groups(scores, field);
            if (!groups.isEmpty()) {
                b.append('\n').append(groups);
            }
        }
        return b.toString();
    }

    /** The fields of a split pair's name (see Splits), by which its summaries are grouped. */
    private static final String[] SPLIT_FIELDS = {"family", "tier", "sampling"};
    private static final java.util.regex.Pattern SPLIT_NAME = java.util.regex.Pattern.compile(
            "^[a-z]+-\\d+-(.+)-(easy|medium|hard)-(dense|traced|sparse)(-.*)?$");

    /**
     * For the pairs named as a split's are, right pairs and mean accuracies
     * per value of one field of the name, as a Markdown table; "" when no
     * pair has such a name.
     */
    static String groups(List<Score> scores, int field) {
        java.util.Map<String, List<Score>> by = new java.util.TreeMap<>();
        for (Score s : scores) {
            java.util.regex.Matcher m = SPLIT_NAME.matcher(s.name());
            if (m.matches()) {
                by.computeIfAbsent(m.group(field + 1), k -> new java.util.ArrayList<>()).add(s);
            }
        }
        if (by.isEmpty()) {
            return "";
        }
        StringBuilder b = new StringBuilder(String.format(Locale.ROOT,
                "| %s | right | mean accuracy | over all points |%n|---|---:|---:|---:|%n", SPLIT_FIELDS[field]));
        for (java.util.Map.Entry<String, List<Score>> e : by.entrySet()) {
            List<Score> g = e.getValue();
            int right = right(g);
            b.append(String.format(Locale.ROOT, "| %s | %d/%d (%.0f %%) | %.3f | %.3f |%n", e.getKey(), right, g.size(),
                    100.0 * right / g.size(), mean(g, false), mean(g, true)));
        }
        return b.toString();
    }

    public static void writeCsv(File file, String method, List<Score> scores) throws IOException {
        StringBuilder b = new StringBuilder(CSV_HEADER).append('\n');
        for (Score s : scores) {
            boolean measured = !Double.isNaN(s.explained());
            b.append(String.format(Locale.ROOT, "%s,%s,%.4f,%.4f,%d,%d,%s,%d,%d,%.3f,%s,%s,%s,%s,%.4f,%s,%s,%s%n", s.name(), method,
                    s.accuracy(), s.adjustedRand(), s.predictedParts(), s.trueParts(), fmt(s.jointError()),
                    s.scoredPoints(), s.excludedPoints(), s.resolution(), share(s.explained()),
                    measured ? String.valueOf(s.unlinkedSets()) : "", measured ? (s.reliable() ? "yes" : "no") : "",
                    s.stoppedAtTimeLimit() ? "yes" : "no", s.accuracyAll(), energy(s.energy()), energy(s.truthEnergy()),
                    Double.isNaN(s.millis()) ? "n/a" : String.format(Locale.ROOT, "%.0f", s.millis())));
        }
        File dir = file.getAbsoluteFile().getParentFile();
        if (dir != null && !dir.isDirectory() && !dir.mkdirs()) {
            throw new IOException("cannot create folder " + dir);
        }
        Files.write(file.toPath(), b.toString().getBytes(StandardCharsets.UTF_8));
    }

    private static String energy(double v) {
        return Double.isNaN(v) ? "n/a" : String.format(Locale.ROOT, "%.1f", v);
    }

    /**
     * Of the wrong pairs whose energies were priced, on how many the truth
     * costs less than the answer (the search stopped short) and on how many
     * more (the energy prefers the wrong answer); empty when none was priced.
     */
    public static String auditLine(List<Score> scores) {
        int wrong = 0, cheaper = 0;
        for (Score s : scores) {
            if (!Double.isNaN(s.energy()) && !s.isCorrect(RIGHT_ACCURACY)) {
                wrong++;
                cheaper += s.truthEnergy() < s.energy() ? 1 : 0;
            }
        }
        if (wrong == 0) {
            return "";
        }
        return String.format(Locale.ROOT, "energy audit of the %d wrong pairs: the truth costs less than the answer "
                + "on %d (the search stopped short), more on %d (the energy prefers the wrong answer)%n", wrong, cheaper,
                wrong - cheaper);
    }

    static String share(double v) {
        return Double.isNaN(v) ? "n/a" : String.format(Locale.ROOT, "%.4f", v);
    }

    static String fmt(double v) {
        return Double.isNaN(v) ? "n/a" : String.format(Locale.ROOT, "%.2f", v);
    }

    static double mean(List<Score> scores, boolean allPoints) {
        double s = 0;
        for (Score x : scores) {
            s += allPoints ? x.accuracyAll() : x.accuracy();
        }
        return scores.isEmpty() ? Double.NaN : s / scores.size();
    }

    static double median(List<Score> scores) {
        double[] a = new double[scores.size()];
        for (int i = 0; i < a.length; i++) {
            a[i] = scores.get(i).accuracy();
        }
        Arrays.sort(a);
        return medianOfSorted(a, a.length);
    }

    /** The median of the first n values of an ascending array; NaN for none. */
    private static double medianOfSorted(double[] a, int n) {
        return n == 0 ? Double.NaN : (n % 2 == 1 ? a[n / 2] : 0.5 * (a[n / 2 - 1] + a[n / 2]));
    }
}
