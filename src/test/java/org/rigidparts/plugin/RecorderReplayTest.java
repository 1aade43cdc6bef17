package org.rigidparts.plugin;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

import ij.ImagePlus;
import ij.Macro;
import ij.WindowManager;
import ij.gui.Roi;
import ij.measure.ResultsTable;
import ij.plugin.frame.Recorder;
import java.awt.GraphicsEnvironment;
import java.io.File;
import org.junit.jupiter.api.Test;
import org.rigidparts.TestFiles;
import org.rigidparts.imagej.StackFiles;

/**
 * What ImageJ's Macro Recorder records for the dialog replays to the same
 * result. The plain ImageJ dialog needs a display: CI runs the tests under
 * xvfb-run; without a display this test is skipped.
 */
class RecorderReplayTest {
    /** Runs the command with the given macro options on a macro-like thread; returns the recorded options. */
    private static String runRecorded(ImagePlus imp, String options) throws InterruptedException {
        String[] recorded = new String[1];
        Thread t = new Thread(() -> {
            WindowManager.setTempCurrentImage(imp);
            Macro.setOptions(options);
            Recorder.record = true;
            Recorder.recordInMacros = true;
            Recorder.setCommand("Segment Rigid Parts...");
            try {
                new SegmentRigidParts().run("");
                recorded[0] = Recorder.getCommandOptions();
            } finally {
                Recorder.record = false;
                Macro.setOptions(null);
            }
        }, "Run$_recorder-test"); // ImageJ passes macro options only to threads named like this
        t.start();
        t.join();
        return recorded[0];
    }

    private static String describe(ImagePlus imp) {
        StringBuilder b = new StringBuilder();
        for (Roi r : imp.getOverlay().toArray()) {
            b.append(r.getName()).append(' ').append(r.getBounds()).append(';');
        }
        return b.toString();
    }

    @Test
    void recordedOptionsReplayToTheSameResult() throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display: the plain ImageJ dialog needs one (CI uses xvfb-run)");
        File case1 = new File(TestFiles.testData(), "chain2-traced.tif");
        ImagePlus first = StackFiles.open(case1);
        // a user who changes two fields and accepts the rest
        String recorded = runRecorded(first, "method=linear seed=3 results_tables");
        assertTrue(recorded != null, "nothing was recorded");
        for (String key : new String[] {"method=linear", "distance=chi2", "layout=joint", "rotation=overlap",
            "grow_radius=auto", "ransac_iterations=5000", "seed=3", "results_tables"}) {
            assertTrue(recorded.contains(key), "recorded: " + recorded);
        }
        // replay, as run("Segment Rigid Parts...", recorded) does (HeadlessImageJTest covers the menu path)
        ImagePlus second = StackFiles.open(case1);
        runRecorded(second, recorded.trim());
        assertEquals(describe(first), describe(second), "the replay drew a different overlay");
        assertTrue(describe(first).contains("linear part 1"));
        // the tables, as a user finds them by name: the 2-part chain has 2 parts and 1 joint
        ResultsTable parts = ResultsTable.getResultsTable(ResultTables.PARTS_TITLE);
        ResultsTable joints = ResultsTable.getResultsTable(ResultTables.JOINTS_TITLE);
        assertEquals(2, parts.size());
        assertEquals("linear", parts.getStringValue("Method", 0));
        assertEquals(1, joints.size());
    }
}
