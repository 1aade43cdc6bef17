package org.rigidparts.cli;

import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.eval.Evaluator;
import org.rigidparts.eval.FeatureStudy;
import org.rigidparts.eval.Score;
import org.rigidparts.feature.FeaturePipeline;
import org.rigidparts.imagej.CaseFiles;
import org.rigidparts.imagej.ImagePoints;
import org.rigidparts.imagej.StackFiles;

/**
 * {@code study}: the feature method's parameter study, as Markdown. Thesis
 * Table 4.1's hand-tuned parameter sets against our derived defaults, and the
 * share of right correspondences per histogram distance (4.4.1), histogram
 * layout and normal orientation.
 */
final class StudyCommand extends Command {
    StudyCommand(PrintStream out, PrintStream err) {
        super(out, err);
    }

    @Override
    int execute(String[] argv) {
        Args a = Args.parse(argv, 1, new HashSet<>(Arrays.asList("out", "thesis-data")),
                Collections.<String>emptySet());
        File cases = new File(a.positional.isEmpty() ? "test-data" : a.positional.get(0));
        File thesis = new File(a.get("thesis-data", "../shared/thesis-data"), "feature/ArticulatedBody3.tif");
        List<CaseFiles> traced = new ArrayList<>(), dense = new ArrayList<>();
        for (File f : CaseFiles.casesIn(cases)) {
            if (f.getName().startsWith("puppet")) {
                (f.getName().contains("-traced") ? traced : dense).add(CaseFiles.read(f));
            }
        }
        if (traced.isEmpty() && dense.isEmpty()) {
            throw new Args.UsageException("no puppet cases with ground truth in " + cases + ".");
        }
        PointSet[] ab3 = thesis.isFile() ? ImagePoints.fromStack(StackFiles.open(thesis)) : null;
        StringBuilder md = new StringBuilder();
        md.append(String.format(Locale.ROOT, "Puppet cases from %s: %d traced, %d dense. ArticulatedBody3: %s.%n%n",
                cases, traced.size(), dense.size(), ab3 == null ? "not found, column left empty" : thesis));
        parameterSets(md, ab3, traced, dense);
        md.append('\n');
        correspondenceTable(md, "Histogram distance (thesis 4.4.1)", ab3, traced, dense, new String[] {"L2", "chi2",
            "KL"}, name -> SegmentationOptions.builder().histogramDistance(name).build());
        md.append('\n');
        correspondenceTable(md, "Histogram layout and normal orientation", ab3, traced, dense,
                new String[] {"joint, unoriented", "separate, unoriented", "joint, oriented", "separate, oriented"},
                name -> SegmentationOptions.builder().histogramLayout(name.startsWith("joint") ? "joint" : "separate")
                        .orientNormals(name.endsWith(" oriented")).build());
        String text = md.toString();
        out.print(text);
        if (a.options.containsKey("out")) {
            try {
                Files.write(new File(a.get("out", "")).toPath(), text.getBytes(StandardCharsets.UTF_8));
            } catch (IOException e) {
                err.println("rigid-parts: cannot write " + a.get("out", "") + ": " + e.getMessage());
                return 1;
            }
        }
        return 0;
    }

    private void parameterSets(StringBuilder md, PointSet[] ab3, List<CaseFiles> traced, List<CaseFiles> dense) {
        md.append("| parameter set | ArticulatedBody3 | traced puppets: mean accuracy, right | "
                + "dense puppets: mean accuracy, right |\n|---|---|---|---|\n");
        for (FeatureStudy.ThesisRow row : FeatureStudy.thesisTable()) {
            md.append(row(String.format(Locale.ROOT, "thesis %d (%s)", row.iteration, row.describe()), row.options(),
                    ab3, traced, dense));
        }
        md.append(row("ours: defaults derived from the data", SegmentationOptions.defaults(), ab3, traced, dense));
    }

    private static String row(String label, SegmentationOptions o, PointSet[] ab3, List<CaseFiles> traced,
            List<CaseFiles> dense) {
        String thesis = "";
        if (ab3 != null) {
            Segmentation s = FeaturePipeline.run(ab3[0], ab3[1], o, org.rigidparts.core.ProgressListener.NONE);
            thesis = s.parts().size() + " parts, " + s.joints().size() + " joints";
        }
        return String.format(Locale.ROOT, "| %s | %s | %s | %s |%n", label, thesis, summary(traced, o),
                summary(dense, o));
    }

    private static String summary(List<CaseFiles> cases, SegmentationOptions o) {
        if (cases.isEmpty()) {
            return "";
        }
        double sum = 0;
        int right = 0;
        for (CaseFiles c : cases) {
            Segmentation s = FeaturePipeline.run(c.points(1), c.points(2), o, org.rigidparts.core.ProgressListener.NONE);
            Score sc = Evaluator.evaluate(c.name(), s, c.truth());
            sum += sc.accuracy();
            right += sc.isCorrect(0.9) ? 1 : 0;
        }
        return String.format(Locale.ROOT, "%.3f, %d of %d", sum / cases.size(), right, cases.size());
    }

    private interface Variant {
        SegmentationOptions options(String name);
    }

    private static void correspondenceTable(StringBuilder md, String title, PointSet[] ab3, List<CaseFiles> traced,
            List<CaseFiles> dense, String[] names, Variant variant) {
        md.append("| ").append(title).append(" | ArticulatedBody3: matches | traced puppets: matches, right | "
                + "dense puppets: matches, right |\n|---|---:|---:|---:|\n");
        for (String name : names) {
            SegmentationOptions o = variant.options(name);
            String thesis = ab3 == null ? "" : Integer.toString(FeatureStudy.correspondences(ab3[0], ab3[1], null, o)[0]);
            md.append(String.format(Locale.ROOT, "| %s | %s | %s | %s |%n", name, thesis, share(traced, o),
                    share(dense, o)));
        }
    }

    private static String share(List<CaseFiles> cases, SegmentationOptions o) {
        if (cases.isEmpty()) {
            return "";
        }
        long found = 0, right = 0;
        for (CaseFiles c : cases) {
            int[] r = FeatureStudy.correspondences(c.points(1), c.points(2), c.truth(), o);
            found += r[0];
            right += r[1];
        }
        return String.format(Locale.ROOT, "%d, %.1f %%", found, 100.0 * right / Math.max(1, found));
    }
}
