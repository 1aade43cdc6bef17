package org.rigidparts.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The fuzz campaign as CI runs it: 300 random stacks, valid and hostile, of
 * seed 1 through both methods at 2 s a run. No run may throw anything but
 * bad input's one sentence, hang, or change its stack.
 */
class FuzzCampaignTest {
    @TempDir
    Path tmp;

    @Test
    void threeHundredStacksCrashNothingHangNothingAndChangeNoInput() {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        PrintStream console = System.out;
        int code;
        try {
            System.setOut(new PrintStream(new ByteArrayOutputStream(), true)); // nothing may print but the report
            code = Main.run(new String[] {"fuzz", "--cases", "300", "--seed", "1", "--time-limit", "2", "--out",
                tmp.toString()}, new PrintStream(out, true), new PrintStream(err, true));
        } finally {
            System.setOut(console);
        }
        String report = new String(out.toByteArray(), StandardCharsets.UTF_8);
        assertEquals("", new String(err.toByteArray(), StandardCharsets.UTF_8), report);
        assertEquals(0, code, report);
        assertTrue(report.contains("\n0 crashes, hangs or changed inputs\n"), report);
        assertTrue(report.matches("(?s).*\nall +300 \\|.*"), report);
    }
}
