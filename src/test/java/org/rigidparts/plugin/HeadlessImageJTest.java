package org.rigidparts.plugin;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.io.File;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.imagej.patcher.LegacyEnvironment;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.rigidparts.TestFiles;

/** The menu command in a headless, patched ImageJ 1.x, as Fiji runs it with --headless. */
class HeadlessImageJTest {
    @TempDir
    Path tmp;

    /** What the run printed on the console, out and err together: the Log and any error when headless. */
    private String printed;

    private List<String> runMacro(String macro, String arg) throws Exception {
        LegacyEnvironment ij1 = new LegacyEnvironment(null, true);
        ij1.disableIJ1PluginDirs();
        ij1.addPluginClasspath(new File("target/classes"));
        PrintStream out = System.out, err = System.err;
        ByteArrayOutputStream console = new ByteArrayOutputStream();
        try {
            PrintStream both = new PrintStream(console, true, "UTF-8");
            System.setOut(both);
            System.setErr(both);
            ij1.runMacro(macro, arg);
        } finally {
            System.setOut(out);
            System.setErr(err);
        }
        printed = new String(console.toByteArray(), StandardCharsets.UTF_8);
        return Files.readAllLines(tmp.resolve("out.txt"), StandardCharsets.UTF_8);
    }

    @Test
    void segmentCommandReplaysMacroOptions() throws Exception {
        String input = new File(TestFiles.testData(), "chain3-dense.tif").getAbsolutePath();
        String out = tmp.resolve("out.txt").toString();
        String macro = String.join("\n",
                "args = split(getArgument(), '|');",
                "open(args[0]);",
                "run('Segment Rigid Parts...', 'method=linear results_tables');",
                "File.saveString('' + Overlay.size + '\\n' + nSlices, args[1]);");
        List<String> lines = runMacro(macro.replace('\'', '"'), input + "|" + out);
        // linear on the 3-part chain, in each of the 2 slices: 3 parts and their numbers, 2 joints and theirs
        assertEquals("20", lines.get(0));
        assertEquals("2", lines.get(1));
        // the Log's summary, and nothing else: no error, no warning, no trace
        String summary = "Rigid Parts \\(linear\\) on chain3-dense\\.tif: 3 parts, 2 joints, resolution 1\\.00 px, "
                + "explained 9\\d\\.\\d%";
        assertTrue(printed.replace("\r", "").trim().matches(summary), printed);
    }

    @Test
    void badInputStopsTheMacro() throws Exception {
        String out = tmp.resolve("out.txt").toString();
        String macro = String.join("\n",
                "newImage('one', '8-bit white', 40, 40, 1);",
                "File.saveString('before', getArgument());",
                "run('Segment Rigid Parts...', 'method=feature');",
                "File.saveString('after', getArgument());");
        List<String> lines = runMacro(macro.replace('\'', '"'), out);
        assertEquals("before", lines.get(0), "the macro went on after the error");
        String sentence = "The image has 1 slice; exactly 2 (one per pose) are needed.";
        assertTrue(printed.contains(sentence), printed);
        assertEquals(printed.indexOf(sentence), printed.lastIndexOf(sentence), "said more than once: " + printed);
        assertFalse(printed.contains("Exception") || printed.contains("\tat "), printed);
    }
}
