package org.rigidparts.plugin;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.ImagePlus;
import ij.gui.OvalRoi;
import ij.gui.Overlay;
import ij.gui.Roi;
import ij.gui.ShapeRoi;
import ij.gui.TextRoi;
import ij.measure.ResultsTable;
import java.io.File;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.rigidparts.TestFiles;
import org.rigidparts.core.InputException;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.core.Segmentation;
import org.rigidparts.imagej.ResultFiles;
import org.rigidparts.imagej.StackFiles;

/** The plugin's GUI-free layer: options, overlays and tables, on a committed case. */
class PluginLayerTest {
    private static ImagePlus chain() {
        return StackFiles.open(new File(TestFiles.testData(), "chain3-dense.tif"));
    }

    @Test
    void macroOptionsParseWithDefaultsAndAuto() {
        PluginOptions o = PluginOptions.parse("method=both distance=L2 ransac_iterations=auto seed=7 label_stack");
        assertEquals("both", o.method);
        assertEquals("L2", o.options.histogramDistance());
        assertEquals(5000, o.options.ransacMaxIterations());
        assertEquals(7, o.options.seed());
        assertTrue(o.labelStack);
        assertEquals("feature", PluginOptions.parse("").method);
        assertEquals("\"fast\" is not a valid method; use feature, linear, energy, both.",
                assertThrows(InputException.class, () -> PluginOptions.parse("method=fast")).getMessage());
        assertEquals("\"big\" is not a number or auto for feature_radius.",
                assertThrows(InputException.class, () -> PluginOptions.parse("feature_radius=big")).getMessage());
        assertEquals(1000, PluginOptions.parse("").options.workingPoints());
        assertEquals(0, PluginOptions.parse("working_points=all").options.workingPoints());
        assertEquals(2500, PluginOptions.parse("working_points=2500").options.workingPoints());
        assertEquals("Working points must be 0 (all) or at least 100: 50.",
                assertThrows(InputException.class, () -> PluginOptions.parse("working_points=50")).getMessage());
    }

    @Test
    void keysAreTheFirstWordsOfTheLabelsAndUnique() {
        java.util.Set<String> keys = new java.util.HashSet<>();
        for (String[] f : PluginOptions.NUMBERS) {
            assertTrue(keys.add(PluginOptions.key(f[0])), "duplicate key " + f[0]);
        }
        assertTrue(keys.contains("ransac_iterations"));
    }

    @Test
    void theDialogsHelpIsInTheJarAndNamesEveryField() {
        String help = PluginOptions.help();
        assertTrue(help.startsWith("<html>") && help.endsWith("</html>\n"), help);
        java.util.List<String> labels = new java.util.ArrayList<>(java.util.Arrays.asList("Method", "Distance",
                "Layout", "Rotation", "Label_stack", "Results_tables", "Debug_overlays", "Save_to"));
        for (String[] f : PluginOptions.NUMBERS) {
            labels.add(f[0].split(" ")[0]);
        }
        for (String label : labels) {
            String words = label.replace('_', ' ');
            assertTrue(help.toLowerCase(java.util.Locale.ROOT).contains(words.toLowerCase(java.util.Locale.ROOT)),
                    "help for " + words);
        }
    }

    @Test
    void overlayHasAMeasurableSelectionAndANumberPerPartPerSliceInMatchingColours() {
        ImagePlus imp = chain();
        byte[] before = ((byte[]) imp.getStack().getPixels(1)).clone();
        List<Segmentation> results = RigidPartsMacro.segment(imp, PluginOptions.parse("method=feature"),
                ProgressListener.NONE);
        Segmentation s = results.get(0);
        Overlay overlay = PartOverlay.of(s);
        Map<String, java.awt.Color> colour = new HashMap<>();
        int selections = 0, numbers = 0, circles = 0;
        for (Roi roi : overlay.toArray()) {
            assertTrue(roi.getPosition() == 1 || roi.getPosition() == 2);
            assertFalse(roi instanceof ij.gui.ImageRoi, "a picture, not a selection: " + roi.getName());
            if (roi instanceof ShapeRoi) {
                selections++;
                String part = roi.getName().replaceAll(", slice \\d", "");
                java.awt.Color c = colour.putIfAbsent(part, roi.getFillColor());
                if (c != null) {
                    assertEquals(c, roi.getFillColor(), "part colours differ between slices: " + part);
                }
                // a dense hull's selection is exactly its part's pixels
                int id = Integer.parseInt(part.replaceAll(".* part ", ""));
                int pose = roi.getPosition(), own = 0;
                for (int i = 0; i < s.points(pose).size(); i++) {
                    own += s.label(pose, i) == id ? 1 : 0;
                }
                assertEquals(own, roi.getContainedPoints().length, roi.getName());
            } else if (roi instanceof TextRoi) {
                numbers++;
            } else if (roi instanceof OvalRoi) {
                circles++;
            }
        }
        assertEquals(2 * s.parts().size(), selections);
        assertEquals(2 * s.parts().size() + 2 * s.joints().size(), numbers);
        assertEquals(2 * s.joints().size(), circles);
        assertArrayEquals(before, (byte[]) imp.getStack().getPixels(1), "the pixels must not change");
    }

    @Test
    void theEnergyMethodIsAChoiceAndDrawsItsPartsAndJoints() {
        ImagePlus imp = chain();
        byte[] before = ((byte[]) imp.getStack().getPixels(2)).clone();
        PluginOptions o = PluginOptions.parse("method=energy debug_overlays");
        List<Object> results = RigidPartsMacro.analyse(imp, o, ProgressListener.NONE);
        assertEquals(1, results.size());
        Segmentation s = (Segmentation) results.get(0);
        assertEquals("energy", s.method());
        // the 3-part chain: three parts and two joints, each drawn in both slices
        assertEquals(3, s.parts().size());
        assertEquals(2, s.joints().size());
        long circles = java.util.Arrays.stream(RigidPartsMacro.overlay(s, o).toArray())
                .filter(r -> r instanceof OvalRoi).count();
        assertEquals(2 * s.joints().size(), circles);
        assertArrayEquals(before, (byte[]) imp.getStack().getPixels(2), "the pixels must not change");
    }

    @Test
    void bothMethodsFillTheTablesWithAMethodColumn() {
        List<Segmentation> results = RigidPartsMacro.segment(chain(), PluginOptions.parse("method=both"),
                ProgressListener.NONE);
        assertEquals(2, results.size());
        ResultsTable parts = new ResultsTable(), joints = new ResultsTable();
        for (Segmentation s : results) {
            ResultTables.addParts(parts, s);
            ResultTables.addJoints(joints, s);
        }
        int expected = results.get(0).parts().size() + results.get(1).parts().size();
        assertEquals(expected, parts.size());
        assertEquals("feature", parts.getStringValue("Method", 0));
        assertEquals("linear", parts.getStringValue("Method", parts.size() - 1));
        assertEquals(results.get(0).joints().size() + results.get(1).joints().size(), joints.size());
        // the 3-part chain: three parts and two joints by both methods
        assertEquals(3, results.get(0).parts().size());
        assertEquals(3, results.get(1).parts().size());
    }

    @Test
    void evaluationAgainstTheTruthBesideTheFile() {
        ImagePlus imp = chain();
        ResultsTable t = EvaluateAgainstGroundTruth.evaluate(imp, PluginOptions.parse("method=both"));
        assertEquals(2, t.size());
        assertEquals("feature", t.getStringValue("Method", 0));
        assertEquals(1.0, t.getValue("Accuracy", 0), 1e-3);
        assertEquals(3, t.getValue("Parts", 1), 0);
        ImagePlus unsaved = new ImagePlus("unsaved", imp.getStack());
        assertEquals("The image was not opened from a file, so its ground truth cannot be found.",
                assertThrows(InputException.class,
                        () -> EvaluateAgainstGroundTruth.evaluate(unsaved, PluginOptions.parse(""))).getMessage());
    }

    @Test
    void debugOverlaysShowMatchesAxesAndSubClusters() {
        PluginOptions o = PluginOptions.parse("method=both debug_overlays");
        List<Object> results = RigidPartsMacro.analyse(chain(), o, ProgressListener.NONE);
        java.util.Set<String> names = new java.util.HashSet<>();
        for (Object r : results) {
            for (Roi roi : RigidPartsMacro.overlay(r, o).toArray()) {
                names.add(roi.getName().replaceAll(" \\d+, slice \\d", "").replaceAll(", slice \\d", ""));
            }
        }
        assertTrue(names.contains("feature matches"), names.toString());
        assertTrue(names.contains("RANSAC inliers"), names.toString());
        assertTrue(names.contains("linear axis part"), names.toString());
        assertTrue(names.contains("linear sub cluster"), names.toString());
        // without the option: parts and joints only
        for (Roi roi : RigidPartsMacro.overlay(results.get(1), PluginOptions.parse("method=both")).toArray()) {
            assertTrue(roi.getName().contains("part") || roi.getName().contains("joint"), roi.getName());
        }
    }

    @Test
    void saveToWritesEachMethodsFilesIntoAFolderItMakes(@org.junit.jupiter.api.io.TempDir java.nio.file.Path tmp)
            throws java.io.IOException {
        ImagePlus imp = chain();
        File dir = tmp.resolve("made/by/save_to").toFile();
        PluginOptions o = PluginOptions.parse("method=both save_to=[" + dir + "]");
        RigidPartsMacro.save(imp, RigidPartsMacro.analyse(imp, o, ProgressListener.NONE), o);
        for (String method : new String[] {"feature", "linear"}) {
            for (String suffix : ResultFiles.SUFFIXES) {
                assertTrue(new File(dir, "chain3-dense-" + method + suffix).isFile(), method + suffix);
            }
        }
        // the 3-part chain: a header and 3 rows of parts in the feature table
        assertEquals(4, java.nio.file.Files.readAllLines(new File(dir, "chain3-dense-feature-parts.csv").toPath())
                .size());

        File blocker = tmp.resolve("a-file").toFile();
        assertTrue(blocker.createNewFile());
        PluginOptions bad = PluginOptions.parse("method=linear save_to=[" + new File(blocker, "sub") + "]");
        assertEquals("Cannot create the folder " + new File(blocker, "sub") + ".", assertThrows(InputException.class,
                () -> RigidPartsMacro.save(imp, RigidPartsMacro.analyse(imp, bad, ProgressListener.NONE), bad))
                .getMessage());
        assertEquals("chain3-dense", RigidPartsMacro.fileStem(imp));
        assertEquals("a_b", RigidPartsMacro.fileStem(new ImagePlus("a/b.tif", new ij.process.ByteProcessor(2, 2))));
    }

    @Test
    void moreThanTwoSlicesIsAClearError() {
        ImagePlus one = new ImagePlus("one", new ij.process.ByteProcessor(5, 5));
        assertEquals("The image has 1 slice; exactly 2 (one per pose) are needed.",
                assertThrows(InputException.class, () -> SegmentRigidParts.twoSlices(one)).getMessage());
    }
}
