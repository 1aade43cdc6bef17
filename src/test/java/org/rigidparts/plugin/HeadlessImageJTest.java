package org.rigidparts.plugin;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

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

    private List<String> runMacro(String macro, String arg) throws Exception {
        LegacyEnvironment ij1 = new LegacyEnvironment(null, true);
        ij1.disableIJ1PluginDirs();
        ij1.addPluginClasspath(new File("target/classes"));
        ij1.runMacro(macro, arg);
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
        // linear on the 3-part chain: 3 parts and 2 joints in each of the 2 slices
        assertEquals("10", lines.get(0));
        assertEquals("2", lines.get(1));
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
    }
}
