package org.rigidparts.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.ImagePlus;
import ij.ImageStack;
import ij.process.ByteProcessor;
import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.rigidparts.TestFiles;
import org.rigidparts.imagej.ResultFiles;
import org.rigidparts.imagej.StackFiles;
import org.rigidparts.io.CsvTables;

class MainTest {
    @TempDir
    Path tmp;

    private final ByteArrayOutputStream out = new ByteArrayOutputStream();
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();

    private int run(String... args) {
        return Main.run(args, new PrintStream(out, true), new PrintStream(err, true));
    }

    private String err() {
        return new String(err.toByteArray(), StandardCharsets.UTF_8);
    }

    private String out() {
        return new String(out.toByteArray(), StandardCharsets.UTF_8);
    }

    @Test
    void segmentWithoutFilesRunsTheBundledSample() throws IOException {
        File dir = tmp.toFile();
        assertEquals(0, run("segment", "--out", dir.getPath()));
        String stem = SegmentCommand.SAMPLE_NAME;
        for (String suffix : ResultFiles.SUFFIXES) {
            assertTrue(new File(dir, stem + suffix).isFile(), "missing " + stem + suffix);
        }
        // the sample is a committed case: its ten parts and nine joints, as its truth has them
        String line = out().replace("\r", "").trim();
        String expected = "sample puppet-arms-dense.tif: 10 parts, 9 joints, explained (9\\d\\.\\d)%, (\\d+) ms -> "
                + java.util.regex.Pattern.quote(new File(dir, stem + "-*").getPath());
        java.util.regex.Matcher m = java.util.regex.Pattern.compile(expected).matcher(line);
        assertTrue(m.matches(), line);
        assertEquals("", err(), "a single input prints nothing else");
        List<String> parts = Files.readAllLines(new File(dir, stem + "-parts.csv").toPath());
        assertEquals(CsvTables.PARTS_HEADER, parts.get(0));
        assertEquals(11, parts.size(), parts.toString());
        for (String row : parts.subList(1, parts.size())) {
            assertTrue(row.endsWith(",no,dark_on_light,lines"), "time limit, polarity, hull: " + row);
        }
        List<String> joints = Files.readAllLines(new File(dir, stem + "-joints.csv").toPath());
        assertEquals(CsvTables.JOINTS_HEADER, joints.get(0));
        assertEquals(10, joints.size(), joints.toString());
        // the label stack scored against the sample's truth, as evaluate --labels does
        out.reset();
        assertEquals(0, run("evaluate", "--labels", new File(dir, stem + "-labels.tif").getPath(),
                new File(TestFiles.testData(), stem + ".tif").getPath()));
        assertTrue(out().endsWith("success 1/1 (100.0 %)\n"), out());
        ImagePlus labels = StackFiles.open(new File(dir, stem + "-labels.tif"));
        assertEquals(2, labels.getStackSize());
        assertEquals(16, labels.getBitDepth());
    }

    @Test
    void aFolderWithBadFilesWritesEveryGoodOnesResultsAndCountsTheRest() throws IOException {
        File in = new File(tmp.toFile(), "in"), outDir = new File(tmp.toFile(), "out");
        assertTrue(in.mkdirs());
        Files.copy(new File(TestFiles.testData(), "chain2-traced.tif").toPath(), new File(in, "a.tif").toPath());
        Files.write(new File(in, "b.tif").toPath(), "not an image".getBytes(StandardCharsets.UTF_8));
        ByteProcessor one = new ByteProcessor(20, 20);
        one.setValue(255);
        one.fill();
        StackFiles.save(new ImagePlus("c", one), new File(in, "c.tif"));
        Files.copy(new File(TestFiles.testData(), "chain3-traced.tif").toPath(), new File(in, "d.tif").toPath());
        String[] files = {new File(in, "a.tif").getPath(), new File(in, "b.tif").getPath(),
            new File(in, "c.tif").getPath(), new File(in, "d.tif").getPath()};
        PrintStream console = System.out;
        try {
            System.setOut(new PrintStream(new ByteArrayOutputStream(), true)); // ImageJ's own reader complaints
            assertEquals(1, run(concat(new String[] {"segment", "--threads", "2", "--out", outDir.getPath()}, files)));
        } finally {
            System.setOut(console);
        }
        String[] printed = out().replace("\r", "").split("\n");
        assertEquals(2, printed.length, out());
        assertTrue(printed[0].startsWith(files[0] + ": 2 parts, 1 joints"), printed[0]);
        assertTrue(printed[1].startsWith(files[3] + ": 3 parts, 2 joints"), printed[1]);
        for (String stem : new String[] {"a", "d"}) {
            for (String suffix : ResultFiles.SUFFIXES) {
                assertTrue(new File(outDir, stem + suffix).isFile(), "missing " + stem + suffix);
            }
        }
        List<String> lines = java.util.Arrays.asList(err().replace("\r", "").split("\n"));
        assertEquals(4 + 3, lines.size(), err()); // four start lines, two failures and the count
        assertTrue(lines.contains("rigid-parts: Cannot read " + files[1] + " as an image (a TIFF stack is expected)."),
                err());
        assertTrue(lines.contains("rigid-parts: " + files[2] + ": The image has 1 slice; exactly 2 (one per pose) "
                + "are needed."), err());
        assertEquals("rigid-parts: 2 of 4 inputs failed.", lines.get(lines.size() - 1));
        assertFalse(err().contains("Exception"), err());
    }

    @Test
    void aTimeLimitReturnsTheResultSoFarAndSaysSoEverywhere() throws IOException {
        File dir = tmp.toFile();
        File input = new File(TestFiles.testData(), "puppet-arms-traced.tif");
        // a millisecond: passed before the first part is found, so only that part's search runs
        assertEquals(0, run("segment", "--time-limit", "0.001", "--out", dir.getPath(), input.getPath()));
        assertTrue(out().contains(", stopped at the time limit"), out());
        List<String> parts = Files.readAllLines(new File(dir, "puppet-arms-traced-parts.csv").toPath());
        assertTrue(parts.size() >= 2, parts.toString());
        for (String row : parts.subList(1, parts.size())) {
            assertTrue(row.endsWith(",yes,dark_on_light,lines"), row);
        }
        File csv = new File(dir, "scores.csv");
        out.reset();
        assertEquals(0, run("evaluate", "--time-limit", "0.001", "--csv", csv.getPath(), input.getPath()));
        List<String> rows = Files.readAllLines(csv.toPath());
        int column = java.util.Arrays.asList(rows.get(0).split(",")).indexOf("stopped_at_time_limit");
        assertTrue(column >= 0, rows.get(0));
        assertEquals("yes", rows.get(1).split(",")[column], rows.get(1));
    }

    @Test
    void severalFilesInParallelGiveTheResultsOfOneThreadInInputOrder() throws IOException {
        File one = new File(tmp.toFile(), "one"), two = new File(tmp.toFile(), "two");
        String[] files = {new File(TestFiles.testData(), "chain2-traced.tif").getPath(), new File(TestFiles.testData(), "chain3-traced.tif").getPath(),
            new File(TestFiles.testData(), "lamp-traced.tif").getPath()};
        assertEquals(0, run(concat(new String[] {"segment", "--threads", "1", "--out", one.getPath()}, files)));
        out.reset();
        assertEquals(0, run(concat(new String[] {"segment", "--threads", "3", "--profile", "--out", two.getPath()},
                files)));
        String printed = out();
        assertTrue(printed.indexOf("chain2-traced") < printed.indexOf("chain3-traced")
                && printed.indexOf("chain3-traced") < printed.indexOf("lamp-traced"), printed);
        assertTrue(printed.matches("(?s).*  RANSAC +[\\d.]+ ms.*"), printed);
        for (String stem : new String[] {"chain2-traced", "chain3-traced", "lamp-traced"}) {
            for (String suffix : new String[] {"-labels.tif", "-parts.csv", "-joints.csv"}) {
                assertTrue(java.util.Arrays.equals(Files.readAllBytes(new File(one, stem + suffix).toPath()),
                        Files.readAllBytes(new File(two, stem + suffix).toPath())), stem + suffix);
            }
        }
    }

    private static String[] concat(String[] a, String[] b) {
        String[] c = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, c, a.length, b.length);
        return c;
    }

    @Test
    void evaluateScoresACaseAndWritesCsv() throws IOException {
        File csv = new File(tmp.toFile(), "scores.csv");
        assertEquals(0, run("evaluate", "--method", "linear", "--csv", csv.getPath(),
                new File(TestFiles.testData(), "chain2-dense.tif").getPath()));
        assertTrue(out().contains("chain2-dense"), out());
        List<String> lines = Files.readAllLines(csv.toPath());
        assertEquals(2, lines.size());
        assertTrue(lines.get(1).startsWith("chain2-dense,linear,1.0000,1.0000,2,2,"), lines.get(1));
    }

    @Test
    void evaluateWithTheTrueMotionsAsProposalsNeedsTheEnergyMethodAndTheirFile() throws IOException {
        String chain = new File(TestFiles.testData(), "chain3-dense.tif").getPath();
        File csv = new File(tmp.toFile(), "ceiling.csv");
        assertEquals(0, run("evaluate", "--method", "energy", "--proposals", "truth", "--csv", csv.getPath(), chain));
        List<String> lines = Files.readAllLines(csv.toPath());
        assertTrue(lines.get(1).startsWith("chain3-dense,energy+truth,1.0000,"), lines.get(1));
        assertEquals(2, run("evaluate", "--proposals", "truth", chain));
        assertTrue(err().contains("needs --method energy"), err());
        // a case without its true motions: one line for it, and the batch goes on
        File dir = tmp.resolve("no-motions").toFile();
        dir.mkdirs();
        for (String suffix : new String[] {".tif", "-truth.tif", "-truth.csv"}) {
            Files.copy(new File(TestFiles.testData(), "chain2-dense" + suffix).toPath(),
                    new File(dir, "chain2-dense" + suffix).toPath());
        }
        err.reset();
        assertEquals(1, run("evaluate", "--method", "energy", "--proposals", "truth",
                new File(dir, "chain2-dense.tif").getPath(), chain));
        assertTrue(err().contains("has no true motions"), err());
        assertTrue(out().contains("chain3-dense"), out());
    }

    @Test
    void evaluateScoresAGivenLabelStack() {
        File dir = tmp.toFile();
        File input = new File(TestFiles.testData(), "chain3-traced.tif");
        assertEquals(0, run("segment", "--out", dir.getPath(), input.getPath()));
        out.reset();
        assertEquals(0, run("evaluate", "--labels", new File(dir, "chain3-traced-labels.tif").getPath(),
                input.getPath()));
        assertTrue(out().contains("chain3-traced"), out());
        assertTrue(out().contains("given"), out());
    }

    @Test
    void badInputsGiveOneClearLineAndNonZeroExit() throws IOException {
        File dir = tmp.toFile();
        assertEquals(1, run("segment", "--out", dir.getPath(), "no/such/file.tif"));
        assertEquals("rigid-parts: File not found: no" + File.separator + "such" + File.separator + "file.tif.\n",
                err().replace("\r", ""));

        err.reset();
        File one = new File(dir, "one.tif");
        ByteProcessor bp = new ByteProcessor(20, 20);
        bp.setValue(255);
        bp.fill();
        bp.set(3, 3, 0);
        StackFiles.save(new ImagePlus("one", bp), one);
        assertEquals(1, run("segment", "--out", dir.getPath(), one.getPath()));
        assertTrue(err().contains("The image has 1 slice; exactly 2 (one per pose) are needed."), err());

        err.reset();
        ImageStack s = new ImageStack(20, 20);
        s.addSlice(bp.duplicate());
        s.addSlice(bp.duplicate());
        File few = new File(dir, "few.tif");
        StackFiles.save(new ImagePlus("few", s), few);
        assertEquals(1, run("segment", "--out", dir.getPath(), few.getPath()));
        assertTrue(err().contains("Pose 1 has 1 point; at least 10 are needed."), err());

        err.reset();
        File notImage = new File(dir, "notes.tif");
        Files.write(notImage.toPath(), "hello".getBytes(StandardCharsets.UTF_8));
        // ImageJ's opener prints its own complaint to System.out when headless: only ours may show
        PrintStream console = System.out;
        ByteArrayOutputStream printed = new ByteArrayOutputStream();
        int code;
        try {
            System.setOut(new PrintStream(printed, true));
            code = run("segment", "--out", dir.getPath(), notImage.getPath());
        } finally {
            System.setOut(console);
        }
        assertEquals(1, code);
        assertTrue(err().contains("Cannot read"), err());
        assertFalse(err().contains("Exception"), err());
        assertEquals("", new String(printed.toByteArray(), StandardCharsets.UTF_8));

        err.reset();
        out.reset();
        assertEquals(1, run("evaluate", few.getPath()));
        assertTrue(err().contains("No ground truth beside"), err());
        assertEquals("", out(), "a run whose every case failed prints no table");
    }

    /** A TIFF header that claims two 60000 x 60000 slices, with no pixels behind it. */
    private static byte[] hugeTiffHeader() {
        java.nio.ByteBuffer b = java.nio.ByteBuffer.allocate(512).order(java.nio.ByteOrder.LITTLE_ENDIAN);
        byte[] desc = "ImageJ=1.54p\nimages=2\nslices=2\n\0".getBytes(StandardCharsets.US_ASCII);
        b.put((byte) 'I').put((byte) 'I').putShort((short) 42).putInt(8);
        short entries = 9;
        b.putShort(entries);
        int descOffset = 8 + 2 + entries * 12 + 4;
        int[][] tags = {{256, 4, 1, 60000}, {257, 4, 1, 60000}, {258, 3, 1, 8}, {259, 3, 1, 1}, {262, 3, 1, 1},
            {270, 2, desc.length, descOffset}, {273, 4, 1, 400}, {277, 3, 1, 1}, {279, 4, 1, 60000 * 60000}};
        for (int[] t : tags) {
            b.putShort((short) t[0]).putShort((short) t[1]).putInt(t[2]);
            if (t[1] == 3) {
                b.putShort((short) t[3]).putShort((short) 0);
            } else {
                b.putInt(t[3]);
            }
        }
        b.putInt(0);
        b.put(desc);
        return java.util.Arrays.copyOf(b.array(), 512);
    }

    @Test
    void aStackTooLargeForMemoryIsRefusedBeforeReading() throws IOException {
        File huge = new File(tmp.toFile(), "huge.tif");
        Files.write(huge.toPath(), hugeTiffHeader());
        assertEquals(1, run("segment", "--out", tmp.toFile().getPath(), huge.getPath()));
        assertTrue(err().contains("is too large for memory: 60000 x 60000 x 2 pixels need about"), err());
    }

    @Test
    void featureMethodWritesResultsAndDebugPictures() {
        File dir = tmp.toFile();
        assertEquals(0, run("segment", "--method", "feature", "--debug", "--verbose", "--out", dir.getPath()));
        String stem = SegmentCommand.SAMPLE_NAME;
        for (String suffix : new String[] {"-labels.tif", "-parts.csv", "-joints.csv", "-overlay.png", "-overlay.svg",
            "-matches.png", "-aligned.png"}) {
            assertTrue(new File(dir, stem + suffix).isFile(), "missing " + stem + suffix);
        }
        for (String stage : new String[] {"Normals", "FPFH", "Matching", "RANSAC", "Part detection"}) {
            assertTrue(out().contains(stage), "no timing for " + stage + ": " + out());
        }
    }

    @Test
    void tooSparseForFeatureNeighbourhoodsSaysSo() throws IOException {
        File dir = tmp.toFile();
        ImageStack s = new ImageStack(400, 400);
        for (int slice = 0; slice < 2; slice++) {
            ByteProcessor bp = new ByteProcessor(400, 400);
            bp.setValue(255);
            bp.fill();
            for (int k = 0; k < 12; k++) {
                bp.set(20 + 30 * k, 50 + slice * 5 + (k % 2) * 200, 0);
            }
            s.addSlice(bp);
        }
        File sparse = new File(dir, "sparse.tif");
        StackFiles.save(new ImagePlus("sparse", s), sparse);
        assertEquals(1, run("segment", "--method", "feature", "--noise-keep", "0", "--feature-radius", "5", "--out",
                dir.getPath(), sparse.getPath()));
        assertTrue(err().contains("Too few points for feature neighbourhoods"), err());
        assertFalse(err().contains("Exception"), err());
    }

    @Test
    void usageErrorsExitWithTwo() {
        assertEquals(2, run("segment", "--bogus"));
        assertTrue(err().contains("Unknown option --bogus."), err());
        assertEquals(2, run("frobnicate"));
        assertEquals(0, run("--help"));
        assertTrue(out().contains("segment"));
        assertEquals(2, run("segment", "--match-trim", "0.9"));
        assertTrue(err().contains("Match trim must be in [0, 0.5): 0.9."), err());
    }
}
