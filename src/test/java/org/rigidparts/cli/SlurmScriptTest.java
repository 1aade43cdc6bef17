package org.rigidparts.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.rigidparts.TestFiles;

/** scripts/slurm-segment.sh as SLURM runs it: each array task segments its own share of the list. */
class SlurmScriptTest {
    @TempDir
    Path tmp;

    private int task(File list, File out, int id, int count) throws IOException, InterruptedException {
        ProcessBuilder pb = new ProcessBuilder("bash", new File("scripts/slurm-segment.sh").getAbsolutePath(),
                list.getPath(), out.getPath(), "--method", "linear");
        Map<String, String> env = pb.environment();
        env.put("SLURM_ARRAY_TASK_ID", String.valueOf(id + 1));
        env.put("SLURM_ARRAY_TASK_MIN", "1");
        env.put("SLURM_ARRAY_TASK_COUNT", String.valueOf(count));
        String java = new File(System.getProperty("java.home"), "bin/java").getPath();
        env.put("RIGID_PARTS_CMD", java + " -cp " + System.getProperty("java.class.path") + " org.rigidparts.cli.Main");
        pb.redirectErrorStream(true);
        pb.redirectOutput(tmp.resolve("task" + id + ".log").toFile());
        Process p = pb.start();
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), "task " + id + " did not finish");
        return p.exitValue();
    }

    private static boolean hasBash() {
        try {
            return new ProcessBuilder("bash", "-c", "exit 0").start().waitFor() == 0;
        } catch (IOException | InterruptedException e) {
            return false;
        }
    }

    @Test
    void twoTasksShareThreeStacksAndTogetherSegmentEach() throws Exception {
        assumeTrue(hasBash(), "no bash on this machine");
        String[] stems = {"chain2-dense", "chain3-traced", "lamp-traced"};
        File list = tmp.resolve("stacks.txt").toFile();
        StringBuilder b = new StringBuilder();
        for (String stem : stems) {
            b.append(new File(TestFiles.testData(), stem + ".tif").getAbsolutePath()).append("\n\n");
        }
        Files.write(list.toPath(), b.toString().getBytes(StandardCharsets.UTF_8));
        File out = tmp.resolve("results").toFile();
        assertEquals(0, task(list, out, 0, 2), new String(Files.readAllBytes(tmp.resolve("task0.log"))));
        // the first task takes the first and third stacks, and leaves the second to the other
        assertTrue(new File(out, stems[0] + "-parts.csv").isFile());
        assertFalse(new File(out, stems[1] + "-parts.csv").exists());
        assertTrue(new File(out, stems[2] + "-parts.csv").isFile());
        assertEquals(0, task(list, out, 1, 2), new String(Files.readAllBytes(tmp.resolve("task1.log"))));
        for (String stem : stems) {
            for (String kind : org.rigidparts.imagej.ResultFiles.SUFFIXES) {
                assertTrue(new File(out, stem + kind).isFile(), stem + kind);
            }
        }
        // a task with no share of the list has nothing to do, and says so
        assertEquals(0, task(list, out, 4, 5));
        assertTrue(new String(Files.readAllBytes(tmp.resolve("task4.log")), StandardCharsets.UTF_8)
                .contains("no stacks"));
    }
}
