package org.rigidparts.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.rigidparts.core.InputException;

/** One input that fails, by bad input or by a bug, never stops the others. */
class BatchTest {
    @TempDir
    Path tmp;

    private final ByteArrayOutputStream err = new ByteArrayOutputStream();

    private String err() {
        return new String(err.toByteArray(), StandardCharsets.UTF_8).replace("\r", "");
    }

    @Test
    void aBadInputAndABugEachGetOneLineAndTheOthersFinishInOrder() throws Exception {
        Batch batch = new Batch(new PrintStream(err, true), false, tmp.toFile(), "segment a b c d");
        List<Batch.Item<String>> items = Arrays.asList(
                new Batch.Item<>("a.tif", "a", () -> "A"),
                new Batch.Item<>("b.tif", "b", () -> {
                    throw new InputException("The image has 1 slice; exactly 2 (one per pose) are needed.");
                }),
                new Batch.Item<>("c.tif", "c", () -> {
                    throw new ArrayIndexOutOfBoundsException("Index -1 out of bounds for length 1");
                }),
                new Batch.Item<>("d.tif", "d", () -> "D"));
        List<String> reported = new java.util.ArrayList<>();
        batch.run(items, 2, (item, result) -> reported.add(item.stem + "=" + result));

        assertEquals(Arrays.asList("a=A", "d=D"), reported);
        assertEquals(1, batch.finish(items.size()));
        // with two threads a start line may come after an earlier input's failure line
        List<String> starts = new java.util.ArrayList<>(), failures = new java.util.ArrayList<>();
        for (String line : err().split("\n")) {
            (line.matches("rigid-parts: \\[[1-4]/4\\] [a-d]\\.tif") ? starts : failures).add(line);
        }
        File report = new File(tmp.toFile(), "c-error.txt");
        assertEquals(Arrays.asList(
                "rigid-parts: b.tif: The image has 1 slice; exactly 2 (one per pose) are needed.",
                "rigid-parts: c.tif: internal error, a bug in Rigid Parts (java.lang.ArrayIndexOutOfBoundsException: "
                        + "Index -1 out of bounds for length 1); the details are in " + report
                        + ": please report it with the input file.",
                "rigid-parts: 2 of 4 inputs failed."), failures);
        assertEquals(4, new java.util.HashSet<>(starts).size(), "one start line per input: " + starts);
        String text = new String(Files.readAllBytes(report.toPath()), StandardCharsets.UTF_8);
        assertTrue(text.contains("failed on c.tif") && text.contains("segment a b c d"), text);
        assertTrue(text.contains("at org.rigidparts.cli.BatchTest"), "no trace in the report: " + text);
        assertFalse(new File(tmp.toFile(), "b-error.txt").exists(), "bad input is no bug to report");
        assertFalse(err().contains("\tat "), "a trace reached the user without --verbose");
    }

    @Test
    void verboseAlsoPrintsABugsTrace() {
        Batch batch = new Batch(new PrintStream(err, true), true, tmp.toFile(), "segment x");
        batch.run(Arrays.asList(new Batch.Item<String>("x.tif", "x", () -> {
            throw new IllegalStateException("boom");
        })), 1, (item, result) -> fail("a failed input has no result to report"));
        assertEquals(1, batch.finish(1));
        assertTrue(err().contains("\tat org.rigidparts.cli.BatchTest"), err());
        assertFalse(err().contains("inputs failed"), "one input needs no count: " + err());
    }

    @Test
    void aResultThatCannotBeReportedIsThatInputsFailureAlone() {
        Batch batch = new Batch(new PrintStream(err, true), false, tmp.toFile(), "segment p q");
        List<String> reported = new java.util.ArrayList<>();
        batch.run(Arrays.asList(new Batch.Item<>("p.tif", "p", () -> "P"), new Batch.Item<>("q.tif", "q", () -> "Q")),
                1, (item, result) -> {
                    if (item.stem.equals("p")) {
                        throw new InputException("Cannot write the results into out: disk full.");
                    }
                    reported.add(result);
                });
        assertEquals(Arrays.asList("Q"), reported);
        assertEquals(1, batch.failures());
        assertTrue(err().contains("rigid-parts: p.tif: Cannot write the results into out: disk full.\n"), err());
    }
}
