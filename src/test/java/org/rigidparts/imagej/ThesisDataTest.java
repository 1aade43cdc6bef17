package org.rigidparts.imagej;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.File;
import java.util.Arrays;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.MethodSource;
import org.rigidparts.Method;
import org.rigidparts.RigidParts;
import org.rigidparts.TestFiles;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;

/**
 * The thesis's own RGB stacks load and run. They live in ../shared, which a
 * user's clone lacks: then these tests are skipped with a message.
 */
class ThesisDataTest {
    static Stream<File> linearStacks() {
        File dir = new File(TestFiles.thesisData(), "linear");
        File[] files = dir.listFiles((d, n) -> n.endsWith(".tif"));
        if (files == null) {
            return Stream.empty();
        }
        Arrays.sort(files);
        return Arrays.stream(files);
    }

    @Test
    void thesisDataIsPresentOrSkipped() {
        File dir = new File(TestFiles.thesisData(), "linear");
        assumeTrue(dir.isDirectory(), "thesis data not found at " + dir.getAbsolutePath()
                + " (only the developers' machines have ../shared); skipping the thesis-data tests");
        assertEquals(14, linearStacks().count());
    }

    /**
     * A smoke test: most of these stacks come with no part count (the thesis
     * reports counts at hand-tuned thresholds only, Table 3.1), so it checks
     * only that every stack loads and gives a well-formed segmentation.
     */
    // without ../shared the source is empty; thesisDataIsPresentOrSkipped says why
    @ParameterizedTest(name = "{0}", allowZeroInvocations = true)
    @MethodSource("linearStacks")
    void smokeTestEveryLinearStackGivesAWellFormedSegmentation(File f) {
        PointSet[] p = ImagePoints.fromStack(StackFiles.open(f));
        assertTrue(p[0].size() >= 20 && p[1].size() >= 20, f + ": " + p[0].size() + " / " + p[1].size());
        Segmentation s = RigidParts.segment(p[0], p[1], Method.LINEAR, SegmentationOptions.defaults());
        assertTrue(s.parts().size() >= 1);
        assertEquals(p[0].size(), s.labels(1).length);
        assertEquals(p[1].size(), s.labels(2).length);
        for (int pose = 1; pose <= 2; pose++) {
            for (int l : s.labels(pose)) {
                assertTrue(l == 0 || s.part(l) != null, f + ": label " + l + " of no part");
            }
        }
        for (org.rigidparts.core.Joint j : s.joints()) {
            assertTrue(s.part(j.partA()) != null && s.part(j.partB()) != null && j.partA() != j.partB(),
                    f + ": joint " + j.id() + " links " + j.partA() + " and " + j.partB());
        }
    }

    /** The stacks whose part count their names tell and the linear method gets right. */
    @ParameterizedTest(name = "{0}")
    @CsvSource({"2Parts_noNoise.tif, 2, 1", "rigid_1.tif, 1, 0"})
    void stacksNamedForTheirPartsGiveThatMany(String name, int parts, int joints) {
        File f = new File(TestFiles.thesisData(), "linear/" + name);
        assumeTrue(f.isFile(), "thesis data not found at " + f.getAbsolutePath() + "; skipping");
        PointSet[] p = ImagePoints.fromStack(StackFiles.open(f));
        Segmentation s = RigidParts.segment(p[0], p[1], Method.LINEAR, SegmentationOptions.defaults());
        assertEquals(parts, s.parts().size(), name);
        assertEquals(joints, s.joints().size(), name);
    }

    @Test
    void easyShapeGivesTwoParts() {
        // thesis Fig. 3.7: two ellipses; the thesis needed tau = 4.0 for the right count
        File f = new File(TestFiles.thesisData(), "linear/EasyShape.tif");
        assumeTrue(f.isFile(), "thesis data not found at " + f.getAbsolutePath() + "; skipping");
        PointSet[] p = ImagePoints.fromStack(StackFiles.open(f));
        Segmentation s = RigidParts.segment(p[0], p[1], Method.LINEAR, SegmentationOptions.defaults());
        assertEquals(2, s.parts().size());
        assertEquals(1, s.joints().size());
    }
}
