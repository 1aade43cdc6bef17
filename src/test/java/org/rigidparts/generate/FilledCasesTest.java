package org.rigidparts.generate;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.eval.GroundTruth;
import org.rigidparts.imagej.CaseFiles;

class FilledCasesTest {
    private static Set<Long> pixels(PointSet p) {
        Set<Long> out = new HashSet<>();
        for (int i = 0; i < p.size(); i++) {
            out.add((long) p.y(i) << 32 | (long) p.x(i));
        }
        return out;
    }

    @Test
    void filledTwinsAreTheDensePairsObjectsAndReadBackAsTheirHulls() {
        List<CaseSpec> twins = Splits.filledCases(Splits.Split.TUNE, 48);
        assertEquals(24, twins.size(), "the kinds take turns every 24 pairs, dense first");
        int withHoles = 0;
        for (CaseSpec twin : twins.subList(0, 8)) {
            String denseName = twin.name().replace("-filled", "-dense");
            CaseSpec dense = null;
            for (CaseSpec s : Splits.cases(Splits.Split.TUNE, 48)) {
                if (s.name().startsWith(denseName)) {
                    dense = s;
                }
            }
            GeneratedCase f = CaseGenerator.generate(twin), d = CaseGenerator.generate(dense);
            assertEquals(d.width(), f.width());
            RigidTransform[] dm = d.trueMotions(), fm = f.trueMotions();
            assertEquals(dm.length, fm.length, twin.name());
            for (int k = 1; k < dm.length; k++) {
                assertEquals(dm[k].angleDegrees(), fm[k].angleDegrees(), 0, twin.name());
                assertEquals(dm[k].tx(), fm[k].tx(), 0);
                assertEquals(dm[k].ty(), fm[k].ty(), 0);
            }
            assertEquals(d.truth().joints().size(), f.truth().joints().size());
            CaseFiles read = CaseFiles.of(f);
            GroundTruth truth = read.truth();
            for (int pose = 1; pose <= 2; pose++) {
                assertArrayEquals(f.pose(pose).points().xs(), read.points(pose).xs(), "read back as drawn");
                Set<Long> filled = pixels(read.points(pose));
                // widened dense lines are not the boundary; a plain dense hull is, and the filled hull holds it
                if (dense.style.isPlain()) {
                    assertTrue(filled.containsAll(pixels(d.pose(pose).points())), twin.name() + " pose " + pose);
                }
                int unlabelled = 0;
                for (int t : truth.labels(pose)) {
                    unlabelled += t == 0 ? 1 : 0;
                }
                assertTrue(unlabelled <= 4 * twin.specks, "only the specks are no part's");
            }
            for (double[] hole : Holes.of(twin.model())) {
                withHoles += hole == null ? 0 : 1;
            }
        }
        assertTrue(withHoles > 0);
    }
}
