package org.rigidparts.imagej;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.File;
import java.util.Arrays;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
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

    // without ../shared the source is empty; thesisDataIsPresentOrSkipped says why
    @ParameterizedTest(name = "{0}", allowZeroInvocations = true)
    @MethodSource("linearStacks")
    void linearStackLoadsAndRuns(File f) {
        PointSet[] p = ImagePoints.fromStack(StackFiles.open(f));
        assertTrue(p[0].size() >= 20 && p[1].size() >= 20, f + ": " + p[0].size() + " / " + p[1].size());
        Segmentation s = RigidParts.segment(p[0], p[1], Method.LINEAR, SegmentationOptions.defaults());
        assertTrue(s.parts().size() >= 1);
        assertEquals(p[0].size(), s.labels(1).length);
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
