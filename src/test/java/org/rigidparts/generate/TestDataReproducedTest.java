package org.rigidparts.generate;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.rigidparts.TestFiles;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.eval.TrueJoint;
import org.rigidparts.imagej.CaseFiles;

/** The generator still draws exactly the committed test data (remake it with "generate" if this fails on purpose). */
class TestDataReproducedTest {
    static Stream<Arguments> specs() {
        File bench = new File(TestFiles.testData(), "bench");
        return Stream.concat(Catalog.testData().stream().map(s -> Arguments.of(s.name(), s, TestFiles.testData())),
                BenchmarkCatalog.cases().stream().map(s -> Arguments.of("bench/" + s.name(), s, bench)));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("specs")
    void committedCaseMatchesTheGenerator(String name, CaseSpec spec, File dir) {
        GeneratedCase g = CaseGenerator.generate(spec);
        File hull = new File(dir, spec.name() + ".tif");
        assertTrue(hull.isFile(), "missing " + hull);
        CaseFiles c = CaseFiles.read(hull);
        assertEquals(g.width(), c.width());
        assertEquals(g.height(), c.height());
        for (int pose = 1; pose <= 2; pose++) {
            RenderedPose r = g.pose(pose);
            // files list points in raster order; compare as sets of (x, y, label)
            java.util.Set<Long> drawn = new java.util.HashSet<>();
            for (int i = 0; i < r.size(); i++) {
                drawn.add(key(r.x(i), r.y(i), r.truth(i)));
            }
            java.util.Set<Long> stored = new java.util.HashSet<>();
            for (int i = 0; i < c.points(pose).size(); i++) {
                stored.add(key((int) c.points(pose).x(i), (int) c.points(pose).y(i), c.truth().label(pose, i)));
            }
            assertEquals(drawn, stored, spec.name() + " pose " + pose);
        }
        List<TrueJoint> expected = g.trueJoints();
        List<TrueJoint> actual = c.truth().joints();
        assertEquals(expected.size(), actual.size());
        for (int k = 0; k < expected.size(); k++) {
            for (int pose = 1; pose <= 2; pose++) {
                assertEquals(expected.get(k).x(pose), actual.get(k).x(pose), 1e-3);
                assertEquals(expected.get(k).y(pose), actual.get(k).y(pose), 1e-3);
            }
            assertEquals(expected.get(k).partA(), actual.get(k).partA());
            assertEquals(expected.get(k).partB(), actual.get(k).partB());
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("specs")
    void committedTrueMotionsMatchTheGenerator(String name, CaseSpec spec, File dir) {
        RigidTransform[] expected = CaseGenerator.generate(spec).trueMotions();
        File hull = new File(dir, spec.name() + ".tif");
        List<RigidTransform> actual = CaseFiles.read(hull).truth().motions();
        assertEquals(expected.length - 1, actual.size(), spec.name());
        for (int k = 1; k < expected.length; k++) {
            RigidTransform e = expected[k], a = actual.get(k - 1);
            assertEquals(e.angle(), a.angle(), 1e-9, spec.name() + " part " + k);
            assertEquals(e.tx(), a.tx(), 1e-5, spec.name() + " part " + k);
            assertEquals(e.ty(), a.ty(), 1e-5, spec.name() + " part " + k);
        }
    }

    private static long key(int x, int y, int label) {
        return ((long) x << 40) | ((long) y << 20) | label;
    }
}
