package org.rigidparts.plugin;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.ImagePlus;
import ij.ImageStack;
import ij.process.ByteProcessor;
import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;
import net.imagej.patcher.LegacyEnvironment;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.rigidparts.TestFiles;
import org.rigidparts.imagej.StackFiles;

/**
 * The folder macro of docs/batch.md, as committed in docs/macros, run over a
 * folder of two cases and two files that fail in a headless, patched ImageJ
 * 1.x (as Fiji's --headless runs macros): every good stack gets its label
 * stack, both tables and its overlay picture, every bad one a line and an
 * error file, and the macro its last line.
 */
class BatchMacroTest {
    @TempDir
    Path tmp;

    @Test
    void folderMacroWritesLabelsAndTablesPerStack() throws Exception {
        String macro = new String(Files.readAllBytes(new File("docs/macros/segment-folder.ijm").toPath()),
                StandardCharsets.UTF_8);
        String doc = new String(Files.readAllBytes(new File("docs/batch.md").toPath()), StandardCharsets.UTF_8);
        assertTrue(doc.contains(macro), "docs/batch.md no longer shows docs/macros/segment-folder.ijm as it is");

        Path in = Files.createDirectories(tmp.resolve("in"));
        Path out = Files.createDirectories(tmp.resolve("out"));
        String[] cases = {"chain2-traced", "chain3-traced"};
        for (String c : cases) {
            Files.copy(new File(TestFiles.testData(), c + ".tif").toPath(), in.resolve(c + ".tif"),
                    StandardCopyOption.REPLACE_EXISTING);
        }
        // two files that fail, one between the good ones and one after them: neither stops the macro
        Files.write(in.resolve("notes.tif"), "not an image".getBytes(StandardCharsets.UTF_8));
        ImageStack one = new ImageStack(30, 30);
        one.addSlice(new ByteProcessor(30, 30));
        StackFiles.save(new ImagePlus("one", one), in.resolve("one.tif").toFile());
        LegacyEnvironment ij1 = new LegacyEnvironment(null, true);
        ij1.disableIJ1PluginDirs();
        ij1.addPluginClasspath(new File("target/classes"));
        PrintStream console = System.out;
        ByteArrayOutputStream log = new ByteArrayOutputStream();
        try {
            System.setOut(new PrintStream(log, true, "UTF-8")); // a headless ImageJ's Log
            ij1.runMacro(macro, in + " " + out);
        } finally {
            System.setOut(console);
        }
        List<String> printed = java.util.Arrays.asList(new String(log.toByteArray(), StandardCharsets.UTF_8)
                .replace("\r", "").split("\n"));
        assertEquals("4 stacks, 2 failed", printed.get(printed.size() - 1), printed.toString());
        assertTrue(printed.contains("[3] notes.tif: error: Cannot read " + in.resolve("notes.tif")
                + " as an image (a TIFF stack is expected)."), printed.toString());
        assertTrue(printed.contains("[4] one.tif: error: The image has 1 slice; exactly 2 (one per pose) are needed."),
                printed.toString());
        for (String bad : new String[] {"notes", "one"}) {
            assertTrue(Files.isRegularFile(out.resolve(bad + "-error.txt")), bad + ": no error file");
            assertFalse(Files.exists(out.resolve(bad + "-parts.csv")), bad);
        }

        int[] parts = {2, 3};
        for (int k = 0; k < cases.length; k++) {
            assertTrue(printed.get(k).startsWith("[" + (k + 1) + "] " + cases[k] + ".tif: Rigid Parts (feature) on "),
                    printed.get(k));
            assertFalse(Files.exists(out.resolve(cases[k] + "-error.txt")), cases[k]);
            assertTrue(Files.isRegularFile(out.resolve(cases[k] + "-overlay.png")), cases[k] + ": no overlay picture");
            ImagePlus labels = StackFiles.open(out.resolve(cases[k] + "-labels.tif").toFile());
            assertEquals(2, labels.getStackSize(), cases[k]);
            List<String> partRows = Files.readAllLines(out.resolve(cases[k] + "-parts.csv"), StandardCharsets.UTF_8);
            List<String> jointRows = Files.readAllLines(out.resolve(cases[k] + "-joints.csv"), StandardCharsets.UTF_8);
            // a header line, then one row per part and per joint: the chains are right (FeatureRegressionTest)
            assertEquals(parts[k] + 1, partRows.size(), cases[k] + ": " + partRows);
            assertEquals(parts[k], jointRows.size(), cases[k] + ": " + jointRows);
        }
        // the same files, byte for byte, as the CLI's segment writes with its defaults
        Path cli = Files.createDirectories(tmp.resolve("cli"));
        assertEquals(0, org.rigidparts.cli.Main.run(new String[] {"segment", "--out", cli.toString(),
            in.resolve(cases[0] + ".tif").toString()}, new PrintStream(new ByteArrayOutputStream()), System.err));
        for (String suffix : new String[] {"-parts.csv", "-joints.csv", "-overlay.png", "-overlay.svg"}) {
            assertArrayEquals(Files.readAllBytes(cli.resolve(cases[0] + suffix)),
                    Files.readAllBytes(out.resolve(cases[0] + suffix)), cases[0] + suffix);
        }
        // the label stacks by their pixels: ImageJ inside the macro may write the other byte order
        ImagePlus a = StackFiles.open(cli.resolve(cases[0] + "-labels.tif").toFile());
        ImagePlus b = StackFiles.open(out.resolve(cases[0] + "-labels.tif").toFile());
        for (int slice = 1; slice <= 2; slice++) {
            assertArrayEquals((short[]) a.getStack().getPixels(slice), (short[]) b.getStack().getPixels(slice),
                    "labels of slice " + slice);
        }
    }
}
