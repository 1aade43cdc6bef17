package org.rigidparts.cli;

import ij.ImagePlus;
import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.HashSet;
import java.util.List;
import org.rigidparts.Method;
import org.rigidparts.core.InputException;
import org.rigidparts.core.Joint;
import org.rigidparts.core.Resolution;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.eval.Benchmark;
import org.rigidparts.eval.Evaluator;
import org.rigidparts.eval.Score;
import org.rigidparts.imagej.CaseFiles;
import org.rigidparts.imagej.StackFiles;
import org.rigidparts.io.CsvTables;

/** {@code evaluate}: point accuracy, adjusted Rand index, part counts and joint error against ground truth. */
final class EvaluateCommand extends Command {
    EvaluateCommand(PrintStream out, PrintStream err) {
        super(out, err);
    }

    @Override
    int execute(String[] argv) {
        Args a = Args.parse(argv, 1, OptionFlags.with("method", "csv", "labels", "joints", "threads", "proposals"),
                new HashSet<>(Arrays.asList("markdown", "verbose")));
        if (a.positional.isEmpty()) {
            throw new Args.UsageException("evaluate needs a case file or a folder of cases.");
        }
        List<Score> scores = new ArrayList<>();
        String methodName;
        // a bug's report goes beside the scores, or into the working folder without --csv
        File csv = a.options.containsKey("csv") ? new File(a.get("csv", "")).getAbsoluteFile() : null;
        File errorDir = csv != null && csv.getParentFile() != null ? csv.getParentFile() : new File(".");
        Batch batch = new Batch(err, a.has("verbose"), errorDir, String.join(" ", argv));
        int inputs = 1;
        if (a.options.containsKey("labels")) {
            if (a.positional.size() != 1) {
                throw new Args.UsageException("--labels scores one case at a time.");
            }
            methodName = "given";
            scores.add(scoreGiven(new File(a.positional.get(0)), new File(a.get("labels", "")), a.get("joints", null)));
        } else {
            Method method = Method.parse(a.get("method", "feature"));
            methodName = method.key();
            SegmentationOptions options = OptionFlags.parse(a);
            boolean trueMotions = trueMotions(a, method);
            if (trueMotions) {
                methodName = method.key() + "+truth";
            }
            List<Batch.Item<Score>> items = new ArrayList<>();
            for (File f : expand(a.positional)) {
                items.add(new Batch.Item<>(f.getPath(), CaseFiles.stem(f), () -> {
                    CaseFiles c = Batch.read(() -> CaseFiles.read(f));
                    return trueMotions ? Benchmark.scoreWithTrueMotions(c.name(), c.points(1), c.points(2), c.truth(),
                            options) : Benchmark.score(c.name(), c.points(1), c.points(2), c.truth(), method, options);
                }));
            }
            // scores keep the input order, so the output does not depend on the threads
            batch.run(items, threads(a), (item, score) -> scores.add(score));
            inputs = items.size();
        }
        if (scores.isEmpty()) {
            return batch.finish(inputs); // every case failed, each with its own line above: no empty table of NaNs
        }
        out.print(a.has("markdown") ? Benchmark.markdown(methodName, scores) : Benchmark.table(methodName, scores));
        if (a.options.containsKey("csv")) {
            try {
                Benchmark.writeCsv(new File(a.get("csv", "")), methodName, scores);
            } catch (IOException e) {
                err.println("rigid-parts: cannot write " + a.get("csv", "") + ": " + e.getMessage());
                return 1;
            }
        }
        return batch.finish(inputs);
    }

    /** {@code --proposals truth}: the energy method with the true motions as its proposals. */
    private static boolean trueMotions(Args a, Method method) {
        if (!a.options.containsKey("proposals")) {
            return false;
        }
        if (!"truth".equals(a.get("proposals", ""))) {
            throw new Args.UsageException("--proposals takes one value: truth.");
        }
        if (method != Method.ENERGY) {
            throw new Args.UsageException("--proposals truth needs --method energy.");
        }
        return true;
    }

    /** {@code --threads N}, default: one per core. */
    static int threads(Args a) {
        if (!a.options.containsKey("threads")) {
            return Math.max(1, Runtime.getRuntime().availableProcessors());
        }
        try {
            int n = Integer.parseInt(a.get("threads", ""));
            if (n >= 1) {
                return n;
            }
        } catch (NumberFormatException e) {
            // reported below
        }
        throw new Args.UsageException("--threads needs a whole number of at least 1.");
    }

    private static List<File> expand(List<String> paths) {
        List<File> files = new ArrayList<>();
        for (String p : paths) {
            File f = new File(p);
            if (f.isDirectory()) {
                List<File> cases = CaseFiles.casesIn(f);
                if (cases.isEmpty()) {
                    throw new InputException("No cases with ground truth in " + f + ".");
                }
                files.addAll(cases);
            } else {
                files.add(f);
            }
        }
        return files;
    }

    private static Score scoreGiven(File hull, File labelsFile, String jointsPath) {
        CaseFiles c = CaseFiles.read(hull);
        ImagePlus labels = StackFiles.open(labelsFile);
        if (labels.getWidth() != c.width() || labels.getHeight() != c.height()) {
            throw new InputException("The label stack " + labelsFile + " is not the size of " + hull + ".");
        }
        int[] l1 = StackFiles.labelsAt(labels, 1, c.points(1));
        int[] l2 = StackFiles.labelsAt(labels, 2, c.points(2));
        File joints = jointsPath != null ? new File(jointsPath) : defaultJoints(labelsFile);
        List<Joint> js = joints != null && joints.isFile() ? CsvTables.readJoints(joints) : Collections.<Joint>emptyList();
        double r = Math.max(Resolution.medianNearestNeighbourDistance(c.points(1)),
                Resolution.medianNearestNeighbourDistance(c.points(2)));
        return Evaluator.evaluate(c.name(), c.points(1), c.points(2), l1, l2, js, c.truth(), r);
    }

    /** {@code X-labels.tif} has its joints in {@code X-joints.csv}. */
    private static File defaultJoints(File labels) {
        String n = labels.getName();
        if (!n.endsWith("-labels.tif")) {
            return null;
        }
        return new File(labels.getParentFile(), n.substring(0, n.length() - "-labels.tif".length()) + "-joints.csv");
    }
}
