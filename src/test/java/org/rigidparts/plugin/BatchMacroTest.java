package org.rigidparts.plugin;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.ImagePlus;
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
 * folder of two cases in a headless, patched ImageJ 1.x (as Fiji's
 * --headless runs macros): every stack gets its label stack, both tables and
 * its overlay picture through the command's save_to option.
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
        LegacyEnvironment ij1 = new LegacyEnvironment(null, true);
        ij1.disableIJ1PluginDirs();
        ij1.addPluginClasspath(new File("target/classes"));
        ij1.runMacro(macro, in + " " + out);

        int[] parts = {2, 3};
        for (int k = 0; k < cases.length; k++) {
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
        for (String suffix : new String[] {"-parts.csv", "-joints.csv", "-overlay.png"}) {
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
