package org.rigidparts.cli;

import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.util.Arrays;
import java.util.Collections;
import java.util.HashSet;
import java.util.List;
import org.rigidparts.generate.BenchmarkCatalog;
import org.rigidparts.generate.CaseGenerator;
import org.rigidparts.generate.CaseSpec;
import org.rigidparts.generate.Catalog;
import org.rigidparts.generate.GeneratedCase;
import org.rigidparts.generate.Splits;
import org.rigidparts.imagej.CaseFiles;

/**
 * {@code generate}: draws every case of the {@link Catalog} into the output
 * folder and every case of the {@link BenchmarkCatalog} into its
 * {@code bench} sub-folder, each with its ground truth; with
 * {@code --benchmark SPLIT}, the pairs of that split of {@link Splits}
 * instead, and with {@code --filled} as well, the filled silhouettes of
 * that split's dense pairs.
 */
final class GenerateCommand extends Command {
    GenerateCommand(PrintStream out, PrintStream err) {
        super(out, err);
    }

    @Override
    int execute(String[] argv) {
        Args a = Args.parse(argv, 1, new HashSet<>(Arrays.asList("out", "benchmark", "pairs")),
                Collections.singleton("filled"));
        if (a.options.containsKey("benchmark")) {
            Splits.Split split;
            try {
                split = Splits.Split.parse(a.get("benchmark", ""));
            } catch (IllegalArgumentException e) {
                throw new Args.UsageException("--benchmark takes tune, test or final.");
            }
            int pairs = (int) a.getLong("pairs", Splits.DEFAULT_PAIRS);
            if (pairs < 1) {
                throw new Args.UsageException("--pairs needs at least 1.");
            }
            boolean filled = a.has("filled");
            return write(filled ? Splits.filledCases(split, pairs) : Splits.cases(split, pairs),
                    new File(a.get("out", "benchmark-" + split.label() + (filled ? "-filled" : ""))));
        }
        if (a.has("filled")) {
            throw new Args.UsageException("--filled goes with --benchmark.");
        }
        File dir = new File(a.get("out", "test-data"));
        int status = write(Catalog.testData(), dir);
        return status != 0 ? status : write(BenchmarkCatalog.cases(), new File(dir, "bench"));
    }

    private int write(List<CaseSpec> specs, File dir) {
        if (!dir.isDirectory() && !dir.mkdirs()) {
            err.println("rigid-parts: cannot create the folder " + dir);
            return 1;
        }
        for (CaseSpec spec : specs) {
            GeneratedCase c = CaseGenerator.generate(spec);
            try {
                CaseFiles.write(c, dir);
            } catch (IOException e) {
                err.println("rigid-parts: cannot write " + spec.name() + " into " + dir + ": " + e.getMessage());
                return 1;
            }
            out.printf("%s: %d x %d, %d + %d points%n", new File(dir, spec.name() + ".tif"), c.width(), c.height(),
                    c.pose(1).size(), c.pose(2).size());
        }
        return 0;
    }
}
