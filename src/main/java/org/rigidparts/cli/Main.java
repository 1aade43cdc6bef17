package org.rigidparts.cli;

import java.io.PrintStream;
import java.util.Arrays;
import org.rigidparts.core.InputException;
import org.rigidparts.io.FailureReport;

/** The runnable jar: {@code java -jar rigid-parts-cli.jar COMMAND ...}. */
public final class Main {
    static final String USAGE = String.join("\n",
            "Rigid Parts: the rigid parts and joints of an articulated object seen in two poses.",
            "",
            "Usage: java -jar rigid-parts-cli.jar COMMAND [OPTIONS] [FILE...]",
            "",
            "Commands:",
            "  segment   segment two-slice stacks of hulls drawn as lines or filled silhouettes",
            "            [--method feature|linear|energy] [--out DIR] [--threads N] [--verbose] [--profile] [--debug]",
            "            [PARAMETERS] [FILE...]",
            "            With no FILE it runs on the bundled sample puppet pair. Per input it writes",
            "            <stem>-labels.tif, <stem>-parts.csv, <stem>-joints.csv, <stem>-overlay.png and .svg",
            "            into DIR (default: rigid-parts-out). Several files run in parallel, one per",
            "            thread (default: one thread per core; one file uses them for its own search);",
            "            the results do not depend on N. The",
            "            default method is feature; --profile prints the milliseconds of each stage,",
            "            --verbose the parameters too, --debug (feature) writes <stem>-matches.png",
            "            (correspondences, RANSAC inliers) and <stem>-aligned.png.",
            "  evaluate  score segmentations against ground truth (<name>-truth.tif and -truth.csv)",
            "            [--method feature|linear|energy] [--csv FILE] [--markdown] [--threads N] [--verbose] [PARAMETERS]",
            "            CASE_OR_FOLDER...: runs the method on each case and scores it; the last line is",
            "                success K/N (P %): the pairs with the true part count and accuracy >= 0.90;",
            "                before it, the segmentation's time per pair (median, 90th percentile, most; the",
            "                CSV's millis column), best read from a run with --threads 1;",
            "            --labels LABELS.tif [--joints JOINTS.csv] CASE.tif",
            "                scores an existing label stack.",
            "            --method energy --proposals truth: the true motions of generated cases (their",
            "                -truth-motions.csv) are the energy's only proposals: what it makes of perfect ones.",
            "  generate  remake the test data with ground truth  [--out DIR] (default: test-data)",
            "            --benchmark tune|test|final [--pairs N] [--out DIR]: one split of the benchmark of random",
            "            objects of eight families (default 312 pairs, into benchmark-SPLIT); with --filled, the",
            "            split's dense pairs drawn as filled silhouettes with holes (into benchmark-SPLIT-filled)",
            "  study     the feature method's parameter study (thesis Table 4.1, 4.4.1) as Markdown",
            "            [--out FILE] [--thesis-data DIR] [CASE_FOLDER] (defaults: ../shared/thesis-data, test-data)",
            "  fuzz      random valid and hostile stacks through both methods; counts crashes and hangs",
            "            [--cases N] [--first K] [--seed S] [--time-limit S] [--method feature|linear|both]",
            "            [--threads N] [--out DIR] [--verbose]  (defaults: 300 stacks, seed 1, 10 s per run;",
            "            a failing stack is saved into DIR, default rigid-parts-fuzz; exit 1 if any failed)",
            "",
            OptionFlags.HELP,
            "",
            "A file that fails gets one line and the others go on; a bug also leaves its trace in",
            "<stem>-error.txt (in DIR, or beside the --csv of evaluate), on the error stream with --verbose.",
            "Exit status: 0 on success, 1 when an input could not be processed, 2 on wrong usage.");

    private Main() {
    }

    public static void main(String[] args) {
        System.exit(run(args, System.out, System.err));
    }

    /** Runs a command; returns the exit status. Never lets a stack trace reach the user. */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        System.setProperty("java.awt.headless", "true");
        if (args.length == 0 || args[0].equals("--help") || args[0].equals("-h") || args[0].equals("help")) {
            out.println(USAGE);
            return args.length == 0 ? 2 : 0;
        }
        try {
            switch (args[0]) {
                case "segment":
                    return new SegmentCommand(out, err).run(args);
                case "evaluate":
                    return new EvaluateCommand(out, err).run(args);
                case "generate":
                    return new GenerateCommand(out, err).run(args);
                case "study":
                    return new StudyCommand(out, err).run(args);
                case "fuzz":
                    return new FuzzCommand(out, err).run(args);
                default:
                    err.println("rigid-parts: unknown command \"" + args[0] + "\"; see --help.");
                    return 2;
            }
        } catch (Args.UsageException e) {
            err.println("rigid-parts: " + e.getMessage() + " See --help.");
            return 2;
        } catch (InputException e) {
            err.println("rigid-parts: " + e.getMessage());
            return 1;
        } catch (RuntimeException | OutOfMemoryError | StackOverflowError e) {
            // outside the per-input batches: still one line, and the trace only when asked for
            err.println("rigid-parts: " + FailureReport.of(e).sentence(Batch.MEMORY_HINT));
            if (Arrays.asList(args).contains("--verbose")) {
                err.print(FailureReport.of(e).trace());
            }
            return 1;
        }
    }

    static boolean wantsHelp(String[] args) {
        for (String a : args) {
            if (a.equals("--help") || a.equals("-h")) {
                return true;
            }
        }
        return false;
    }
}
