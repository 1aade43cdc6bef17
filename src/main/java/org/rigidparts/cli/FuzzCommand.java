package org.rigidparts.cli;

import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.Arrays;
import java.util.EnumMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.rigidparts.Method;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.generate.FuzzCase;
import org.rigidparts.imagej.FuzzImages;
import org.rigidparts.imagej.StackFiles;
import org.rigidparts.io.FailureReport;

/**
 * {@code fuzz}: random two-slice stacks from a seed, valid and hostile (see
 * FuzzCases), through both pipelines with a time limit per run. Counts what
 * each kind of stack gave, and reports every crash, hang and changed input,
 * with the stack saved so that {@code segment} can reproduce it.
 */
final class FuzzCommand extends Command {
    static final int DEFAULT_CASES = 300;
    static final double DEFAULT_TIME_LIMIT = 10;

    FuzzCommand(PrintStream out, PrintStream err) {
        super(out, err);
    }

    @Override
    int execute(String[] argv) {
        Args a = Args.parse(argv, 1, new HashSet<>(Arrays.asList("cases", "first", "seed", "time-limit", "method",
                "threads", "out")), new HashSet<>(Arrays.asList("verbose")));
        if (!a.positional.isEmpty()) {
            throw new Args.UsageException("fuzz takes no files; it makes its own stacks.");
        }
        int cases = (int) a.getLong("cases", DEFAULT_CASES), first = (int) a.getLong("first", 0);
        if (cases < 1 || first < 0) {
            throw new Args.UsageException("--cases needs at least 1 and --first at least 0.");
        }
        long seed = a.getLong("seed", 1);
        double limit;
        try {
            limit = Double.parseDouble(a.get("time-limit", String.valueOf(DEFAULT_TIME_LIMIT)));
        } catch (NumberFormatException e) {
            throw new Args.UsageException("--time-limit must be a number of seconds.");
        }
        if (!(limit > 0) || Double.isInfinite(limit)) {
            throw new Args.UsageException("--time-limit must be a number of seconds above 0 for fuzz.");
        }
        String which = a.get("method", "both");
        List<Method> methods = which.equals("both") ? Arrays.asList(Method.FEATURE, Method.LINEAR)
                : Arrays.asList(Method.parse(which));
        SegmentationOptions options = SegmentationOptions.builder().timeLimitSeconds(limit).build();
        File outDir = new File(a.get("out", "rigid-parts-fuzz"));
        int threads = EvaluateCommand.threads(a);
        out.printf(Locale.ROOT, "fuzz: %d stacks from seed %d (cases %d-%d), %s, time limit %.0f s per run, "
                + "%d side by side, heap limit %d MB%n", cases, seed, first, first + cases - 1, which, limit,
                threads, Runtime.getRuntime().maxMemory() >> 20);
        Tally tally = new Tally();
        long t0 = System.nanoTime();
        new FuzzRunner(seed, methods, options, threads).run(first, cases, r -> {
            tally.add(r);
            if (a.has("verbose")) {
                out.println(line(r));
            }
            for (FuzzRunner.Run run : r.runs) {
                if (!run.outcome.equals("ok") && !run.outcome.equals("refused")) {
                    err.println("rigid-parts: fuzz: " + run.outcome + ": " + r.fuzzCase.name() + " ("
                            + run.method.key() + "): " + run.detail + saved(r, run, outDir, String.join(" ", argv)));
                }
            }
        });
        out.print(tally.table(methods));
        out.printf(Locale.ROOT, "%d stacks in %.0f s%n", cases, (System.nanoTime() - t0) / 1e9);
        return tally.failures == 0 ? 0 : 1;
    }

    private static String line(FuzzRunner.Result r) {
        StringBuilder b = new StringBuilder("[" + r.index + "] " + r.fuzzCase.name() + ":");
        for (FuzzRunner.Run run : r.runs) {
            b.append(' ').append(run.method.key()).append(' ').append(run.outcome);
            if (run.outcome.equals("ok")) {
                b.append(' ').append(run.parts).append(" parts").append(run.stopped ? " (stopped)" : "");
            }
            b.append(' ').append(run.millis).append(" ms;");
        }
        return b.toString();
    }

    /** Saves the stack of a failed run, and what went wrong, into {@code dir}; says where. */
    private String saved(FuzzRunner.Result r, FuzzRunner.Run run, File dir, String command) {
        String name = r.fuzzCase.name();
        try {
            StackFiles.save(FuzzImages.image(r.fuzzCase), new File(dir, name + ".tif"));
            if (run.thrown != null) {
                FailureReport.of(run.thrown).write(dir, name + "-" + run.method.key(), name, command);
            } else {
                Files.write(new File(dir, name + "-" + run.method.key() + "-error.txt").toPath(),
                        (run.outcome + ": " + run.detail + "\n").getBytes(StandardCharsets.UTF_8));
            }
            return "; saved as " + new File(dir, name + ".tif");
        } catch (IOException e) {
            return "; could not be saved (" + e.getMessage() + ")";
        }
    }

    /** Counts per kind of stack and per method, and the extremes. */
    private static final class Tally {
        final Map<FuzzCase.Kind, int[]> cases = new EnumMap<>(FuzzCase.Kind.class);
        /** Per kind and method: ok, refused, stopped at the time limit, failed. */
        final Map<String, int[]> counts = new LinkedHashMap<>();
        final Map<String, Integer> refusals = new TreeMap<>();
        int failures;
        long slowest = -1;
        String slowestRun = "";
        long heap;
        String heapCase = "";
        long points = -1;
        String pointsCase = "";

        void add(FuzzRunner.Result r) {
            cases.computeIfAbsent(r.fuzzCase.kind(), k -> new int[1])[0]++;
            for (FuzzRunner.Run run : r.runs) {
                int[] c = counts.computeIfAbsent(r.fuzzCase.kind() + "/" + run.method.key(), k -> new int[4]);
                switch (run.outcome) {
                    case "ok":
                        c[run.stopped ? 2 : 0]++;
                        break;
                    case "refused":
                        c[1]++;
                        refusals.merge(shortened(run.detail), 1, Integer::sum);
                        break;
                    default:
                        c[3]++;
                        failures++;
                }
                if (run.millis > slowest) {
                    slowest = run.millis;
                    slowestRun = r.fuzzCase.name() + " (" + run.method.key() + ")";
                }
            }
            if (r.heap > heap) {
                heap = r.heap;
                heapCase = r.fuzzCase.name();
            }
            if (r.points > points) {
                points = r.points;
                pointsCase = r.fuzzCase.name();
            }
        }

        /** A refusal's sentence without the numbers, so that alike ones count together. */
        private static String shortened(String s) {
            String t = s.replaceAll("[0-9][0-9.,]*", "N");
            return t.length() > 70 ? t.substring(0, 70) + "..." : t;
        }

        String table(List<Method> methods) {
            StringBuilder b = new StringBuilder();
            b.append(String.format(Locale.ROOT, "%-12s %6s", "kind", "stacks"));
            for (Method m : methods) {
                b.append(String.format(Locale.ROOT, " | %-7s %4s %7s %7s %6s", m.key(), "ok", "refused", "stopped",
                        "failed"));
            }
            b.append('\n');
            int[][] total = new int[methods.size()][4];
            int stacks = 0;
            for (Map.Entry<FuzzCase.Kind, int[]> e : cases.entrySet()) {
                stacks += e.getValue()[0];
                b.append(String.format(Locale.ROOT, "%-12s %6d", e.getKey().name().toLowerCase(Locale.ROOT),
                        e.getValue()[0]));
                for (int m = 0; m < methods.size(); m++) {
                    int[] c = counts.getOrDefault(e.getKey() + "/" + methods.get(m).key(), new int[4]);
                    b.append(String.format(Locale.ROOT, " | %-7s %4d %7d %7d %6d", "", c[0], c[1], c[2], c[3]));
                    for (int i = 0; i < 4; i++) {
                        total[m][i] += c[i];
                    }
                }
                b.append('\n');
            }
            b.append(String.format(Locale.ROOT, "%-12s %6d", "all", stacks));
            for (int[] c : total) {
                b.append(String.format(Locale.ROOT, " | %-7s %4d %7d %7d %6d", "", c[0], c[1], c[2], c[3]));
            }
            b.append('\n');
            b.append("refusals:\n");
            refusals.entrySet().stream().sorted((x, y) -> y.getValue() - x.getValue()).limit(8)
                    .forEach(e -> b.append(String.format(Locale.ROOT, "  %5d  %s%n", e.getValue(), e.getKey())));
            b.append(String.format(Locale.ROOT, "slowest run: %d ms, %s%n", slowest, slowestRun));
            b.append(String.format(Locale.ROOT, "most points: %d (both slices), %s%n", points, pointsCase));
            b.append(String.format(Locale.ROOT, "most heap in use seen: %d MB, while %s ran%n", heap >> 20, heapCase));
            b.append(String.format(Locale.ROOT, "%d crashes, hangs or changed inputs%n", failures));
            return b.toString();
        }
    }
}
