package org.rigidparts.bench;

import ij.ImagePlus;
import ij.gui.Plot;
import java.awt.Color;
import java.io.File;
import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.rigidparts.Method;
import org.rigidparts.RigidParts;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.generate.LargeHull;

/**
 * The scaling curve: both pipelines on generated puppet pairs from 1,000 to
 * 200,000 hull pixels per pose, warm, one thread, with the peak heap of each
 * run. Run at -Xmx512m, so that finishing at all shows the 512 MB limit holds.
 * Writes docs/images/scaling.png (with ImageJ's Plot) and rewrites the
 * marked tables in docs/benchmarks.md, the JMH one from its CSV results.
 * Each pipeline is measured in a JVM of its own (started with the same
 * class path), so that neither runs on code compiled for the other.
 *
 * <p>Arguments: the JMH CSV file (may be missing) and the docs folder; or
 * {@code --measure METHOD}, the child run of one pipeline.
 */
public final class ScalingRun {
    static final int[] SIZES = {1000, 2000, 5000, 10000, 20000, 50000, 100000, 200000};
    static final int RUNS = 5;
    /**
     * Runs of each pipeline on the smallest pair before any is measured, and
     * seconds at least: ten runs of the linear one take half a second, too
     * little for the JIT to finish compiling it.
     */
    static final int WARM_UP = 10;
    static final int WARM_UP_SECONDS = 20;

    private ScalingRun() {
    }

    public static void main(String[] args) throws IOException, InterruptedException {
        if (args.length == 2 && args[0].equals("--measure")) {
            measure(Method.parse(args[1]));
            return;
        }
        File jmhCsv = new File(args[0]);
        File docs = new File(args[1]);
        Method[] methods = {Method.FEATURE, Method.ENERGY, Method.LINEAR};
        double[][] millis = new double[methods.length][SIZES.length];
        double[][] heapMb = new double[methods.length][SIZES.length];
        int[] points = new int[SIZES.length];
        // Each pipeline in a JVM of its own, as JMH forks: run in one JVM after the feature
        // pipeline, the linear one ran on code the JIT had compiled for the other's profile, and
        // its step from 1,000 to 2,000 points read 3.1 to 4.3 times in runs of the same code.
        for (int m = 0; m < methods.length; m++) {
            Process p = new ProcessBuilder(new File(System.getProperty("java.home"), "bin/java").getPath(),
                    "-Xmx512m", "-Djava.awt.headless=true", "-cp", System.getProperty("java.class.path"),
                    ScalingRun.class.getName(), "--measure", methods[m].key())
                    .redirectErrorStream(true).start();
            java.io.BufferedReader out = new java.io.BufferedReader(
                    new java.io.InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8));
            int s = 0;
            for (String line; (line = out.readLine()) != null;) {
                System.out.println(line);
                String[] f = line.split(" ");
                if (f.length == 4 && f[0].equals(methods[m].key())) {
                    points[s] = Integer.parseInt(f[1]);
                    millis[m][s] = Double.parseDouble(f[2]);
                    heapMb[m][s++] = Double.parseDouble(f[3]);
                }
            }
            if (p.waitFor() != 0 || s != SIZES.length) {
                throw new IllegalStateException("the scaling run of the " + methods[m].key()
                        + " pipeline failed (exit " + p.exitValue() + ", " + s + " of " + SIZES.length + " sizes)");
            }
        }
        plot(points, millis, methods, new File(docs, "images/scaling.png"));
        File md = new File(docs, "benchmarks.md");
        String text = new String(Files.readAllBytes(md.toPath()), StandardCharsets.UTF_8);
        text = replace(text, "scaling", scalingTable(points, millis, heapMb, methods));
        if (jmhCsv.isFile()) {
            text = replace(text, "jmh", JmhTable.markdown(jmhCsv));
        }
        Files.write(md.toPath(), text.getBytes(StandardCharsets.UTF_8));
    }

    /** One pipeline at every size, in this JVM; prints a line "method points millis heapMB" per size. */
    private static void measure(Method method) {
        SegmentationOptions options = SegmentationOptions.defaults();
        // One warm-up run per size leaves the smallest, measured first, on code the JIT has not
        // compiled yet: warm up on it first, so that its time is warm like the rest.
        LargeHull.Pose2D[] first = LargeHull.puppetPair(SIZES[0]);
        long warmUntil = System.nanoTime() + WARM_UP_SECONDS * 1_000_000_000L;
        for (int k = 0; k < WARM_UP || System.nanoTime() < warmUntil; k++) {
            RigidParts.segment(first[0].points, first[1].points, method, options);
        }
        for (int size : SIZES) {
            LargeHull.Pose2D[] pair = LargeHull.puppetPair(size);
            PointSet a = pair[0].points, b = pair[1].points;
            RigidParts.segment(a, b, method, options); // warm-up
            double[] t = new double[RUNS];
            long peak = 0;
            for (int k = 0; k < RUNS; k++) {
                System.gc();
                resetPeaks();
                long t0 = System.nanoTime();
                RigidParts.segment(a, b, method, options);
                t[k] = (System.nanoTime() - t0) / 1e6;
                peak = Math.max(peak, peakHeap());
            }
            Arrays.sort(t);
            System.out.printf(Locale.ROOT, "%s %d %.3f %.3f%n", method.key(), Math.max(a.size(), b.size()),
                    t[RUNS / 2], peak / (1024.0 * 1024.0));
        }
    }

    private static void resetPeaks() {
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                pool.resetPeakUsage();
            }
        }
    }

    /** Sum of the heap pools' peaks since the last reset: an upper bound of the live heap's peak. */
    private static long peakHeap() {
        long sum = 0;
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                sum += pool.getPeakUsage().getUsed();
            }
        }
        return sum;
    }

    static String machine() {
        String cpu = cpuModel();
        return String.format(Locale.ROOT, "%d cores%s, %s %s, %s", Runtime.getRuntime().availableProcessors(),
                cpu.isEmpty() ? "" : " (" + cpu + ")", System.getProperty("java.vm.name"),
                System.getProperty("java.version"), System.getProperty("os.name") + " " + System.getProperty("os.arch"));
    }

    /**
     * The processor's model name from /proc/cpuinfo, or "" where there is
     * none: the tables' numbers belong to a machine, and a shared one may
     * change processors between runs.
     */
    static String cpuModel() {
        java.nio.file.Path info = java.nio.file.Paths.get("/proc/cpuinfo");
        if (!java.nio.file.Files.isReadable(info)) {
            return "";
        }
        try {
            for (String line : java.nio.file.Files.readAllLines(info)) {
                if (line.startsWith("model name")) {
                    return line.substring(line.indexOf(':') + 1).trim();
                }
            }
        } catch (java.io.IOException | RuntimeException e) {
            return "";
        }
        return "";
    }

    private static String scalingTable(int[] points, double[][] millis, double[][] heapMb, Method[] methods) {
        StringBuilder b = new StringBuilder();
        b.append("Measured by `ScalingRun` (").append(machine()).append(", -Xmx512m; each pipeline in a JVM of its ")
                .append("own, median of ").append(RUNS).append(" warm runs, one thread).\n\n");
        b.append("| points per pose |");
        for (Method m : methods) {
            b.append(' ').append(m.key()).append(" ms | ×/doubling | peak heap MB |");
        }
        b.append("\n|---:|");
        for (int m = 0; m < methods.length; m++) {
            b.append("---:|---:|---:|");
        }
        b.append('\n');
        for (int s = 0; s < points.length; s++) {
            b.append("| ").append(String.format(Locale.ROOT, "%,d", points[s])).append(" |");
            for (int m = 0; m < methods.length; m++) {
                String growth = "";
                if (s > 0) {
                    // cost per doubling of the points, from the step before
                    double doublings = Math.log((double) points[s] / points[s - 1]) / Math.log(2);
                    growth = String.format(Locale.ROOT, "%.2f",
                            Math.pow(millis[m][s] / millis[m][s - 1], 1 / doublings));
                }
                b.append(String.format(Locale.ROOT, " %.1f | %s | %.0f |", millis[m][s], growth, heapMb[m][s]));
            }
            b.append('\n');
        }
        return b.toString();
    }

    private static void plot(int[] points, double[][] millis, Method[] methods, File png) {
        double[] x = new double[points.length];
        for (int s = 0; s < points.length; s++) {
            x[s] = points[s];
        }
        Plot plot = new Plot("Scaling", "hull points per pose", "milliseconds per pair");
        plot.setFrameSize(640, 400);
        plot.setAxisXLog(true);
        plot.setAxisYLog(true);
        double lo = Double.POSITIVE_INFINITY, hi = 0;
        for (double[] row : millis) {
            for (double v : row) {
                lo = Math.min(lo, v);
                hi = Math.max(hi, v);
            }
        }
        plot.setLimits(points[0] * 0.8, points[points.length - 1] * 1.25, lo / 2, hi * 2);
        Color[] colours = {new Color(0xd62728), new Color(0x2ca02c), new Color(0x1f77b4)};
        StringBuilder legend = new StringBuilder();
        for (int m = 0; m < methods.length; m++) {
            plot.setColor(colours[m]);
            plot.setLineWidth(2);
            plot.addPoints(x, millis[m], Plot.CONNECTED_CIRCLES);
            legend.append(methods[m].key()).append(" pipeline\n");
        }
        plot.setColor(Color.black);
        plot.addLegend(legend.toString().trim(), "bottom-right");
        ImagePlus imp = plot.getImagePlus();
        png.getParentFile().mkdirs();
        new ij.io.FileSaver(imp).saveAsPng(png.getPath());
    }

    /** Replaces the text between {@code <!-- key:begin -->} and {@code <!-- key:end -->}. */
    static String replace(String text, String key, String body) {
        String begin = "<!-- " + key + ":begin -->", end = "<!-- " + key + ":end -->";
        int a = text.indexOf(begin), b = text.indexOf(end);
        if (a < 0 || b < a) {
            throw new IllegalStateException("docs/benchmarks.md lacks the markers " + begin + " ... " + end);
        }
        return text.substring(0, a + begin.length()) + "\n" + body + text.substring(b);
    }

    /** The JMH results CSV as a Markdown table. */
    static final class JmhTable {
        private JmhTable() {
        }

        static String markdown(File csv) throws IOException {
            List<String> lines = Files.readAllLines(csv.toPath(), StandardCharsets.UTF_8);
            String[] head = parse(lines.get(0));
            int name = col(head, "Benchmark"), score = col(head, "Score"), error = col(head, "Score Error (99.9%)");
            int method = col(head, "Param: method"), workload = col(head, "Param: workload"),
                    size = col(head, "Param: size");
            // pipelines: workload -> method -> {mean, error, median}; stages: stage -> size -> {mean, error}
            java.util.Map<String, java.util.Map<String, String[]>> pipelines = new java.util.LinkedHashMap<>();
            java.util.Map<String, java.util.Map<String, String[]>> stages = new java.util.LinkedHashMap<>();
            List<String> sizes = new ArrayList<>();
            for (String line : lines.subList(1, lines.size())) {
                String[] r = parse(line);
                String bench = r[name];
                boolean thesis = bench.contains("ThesisBenchmark.segment");
                if (bench.contains("PipelineBenchmark.segment") || thesis) {
                    String[] cell = pipelines.computeIfAbsent(r[workload], k -> new java.util.LinkedHashMap<>())
                            .computeIfAbsent(thesis ? "thesis" : r[method], k -> new String[3]);
                    if (bench.endsWith(":p0.50")) {
                        cell[2] = number(r[score]);
                    } else if (!bench.contains(":")) {
                        cell[0] = number(r[score]);
                        cell[1] = number(r[error]);
                    }
                } else if (bench.contains("StageBenchmark.") && !bench.contains(":")) {
                    String stage = bench.substring(bench.lastIndexOf('.') + 1);
                    stages.computeIfAbsent(stage, k -> new java.util.LinkedHashMap<>())
                            .put(r[size], new String[] {number(r[score]), number(r[error])});
                    if (!sizes.contains(r[size])) {
                        sizes.add(r[size]);
                    }
                }
            }
            StringBuilder b = new StringBuilder();
            b.append("Measured by JMH (").append(machine()).append("; one thread, warm JVM; ")
                    .append("ms per pose pair, mean ± 99.9 % interval, and the median).\n\n");
            b.append("| workload | feature: mean | feature: median | energy: mean | energy: median ")
                    .append("| linear: mean | linear: median | thesis's settings: mean | thesis's settings: median |\n");
            b.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
            for (java.util.Map.Entry<String, java.util.Map<String, String[]>> e : pipelines.entrySet()) {
                b.append("| ").append(workloadName(e.getKey())).append(" |");
                for (String m : new String[] {"feature", "energy", "linear", "thesis"}) {
                    String[] c = e.getValue().get(m);
                    b.append(c == null ? " | |" : " " + c[0] + " ± " + c[1] + " | " + c[2] + " |");
                }
                b.append('\n');
            }
            b.append("\nThe thesis's settings are the feature method with `--thesis true` (`ThesisBenchmark`: the ")
                    .append("thesis's choices, every point, no refinement), on the two real pairs only.\n");
            b.append("\nStages of the feature pipeline (`StageBenchmark`, ms per call, mean ± 99.9 %) on ")
                    .append("generated puppet pairs of this many hull pixels per pose. Cleaning, thinning and ")
                    .append("region growing see every point; the other stages run on the working set, as ")
                    .append("in the pipeline.\n\n| stage |");
            for (String z : sizes) {
                b.append(' ').append(String.format(Locale.ROOT, "%,d", Integer.parseInt(z))).append(" |");
            }
            b.append("\n|---|");
            for (int k = 0; k < sizes.size(); k++) {
                b.append("---:|");
            }
            b.append('\n');
            for (java.util.Map.Entry<String, java.util.Map<String, String[]>> e : stages.entrySet()) {
                b.append("| ").append(e.getKey()).append(" |");
                for (String z : sizes) {
                    String[] c = e.getValue().get(z);
                    b.append(c == null ? " |" : " " + c[0] + " ± " + c[1] + " |");
                }
                b.append('\n');
            }
            return b.toString();
        }

        private static String workloadName(String w) {
            switch (w) {
                case "ab3":
                    return "ArticulatedBody3 (thesis, 378 points per pose)";
                case "puppet":
                    return "puppet-arms-dense (about 2,700 points per pose)";
                default:
                    return String.format(Locale.ROOT, "generated puppet, %,d points per pose", Integer.parseInt(w));
            }
        }

        private static String number(String s) {
            try {
                double v = Double.parseDouble(s);
                return Double.isNaN(v) ? "" : String.format(Locale.ROOT, v < 1 ? "%.3f" : v < 100 ? "%.1f" : "%.0f", v);
            } catch (NumberFormatException e) {
                return s;
            }
        }

        private static int col(String[] head, String name) {
            for (int k = 0; k < head.length; k++) {
                if (head[k].equals(name)) {
                    return k;
                }
            }
            throw new IllegalStateException("JMH CSV has no column " + name);
        }

        /** One CSV line with quoted fields. */
        private static String[] parse(String line) {
            List<String> out = new ArrayList<>();
            StringBuilder cur = new StringBuilder();
            boolean quoted = false;
            for (int i = 0; i < line.length(); i++) {
                char c = line.charAt(i);
                if (c == '"') {
                    quoted = !quoted;
                } else if (c == ',' && !quoted) {
                    out.add(cur.toString());
                    cur.setLength(0);
                } else {
                    cur.append(c);
                }
            }
            out.add(cur.toString());
            return out.toArray(new String[0]);
        }
    }
}
