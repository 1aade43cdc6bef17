package org.rigidparts.imagej;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.File;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.rigidparts.Method;
import org.rigidparts.RigidParts;
import org.rigidparts.TestFiles;
import org.rigidparts.core.Part;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;

/** The thesis's own feature-method stacks (chapter 4); skipped with a message where ../shared is absent. */
class ThesisFeatureDataTest {
    private static PointSet[] load(String name) {
        File f = new File(TestFiles.thesisData(), "feature/" + name);
        assumeTrue(f.isFile(), "thesis data not found at " + f.getAbsolutePath()
                + " (only the developers' machines have ../shared); skipping");
        return ImagePoints.fromStack(StackFiles.open(f));
    }

    /** Thesis Fig. 4.17: torso, two upper arms, two forearms, two thighs, two shins. */
    @Test
    void articulatedBody3GivesNineRigidPartsAndEightJoints() {
        PointSet[] p = load("ArticulatedBody3.tif");
        Segmentation s = RigidParts.segment(p[0], p[1], Method.FEATURE, SegmentationOptions.defaults());
        assertEquals(9, s.parts().size());
        assertEquals(8, s.joints().size());
        // the torso did not move between the two tracings; every other part did
        Part torso = s.parts().get(0);
        assertTrue(Math.abs(torso.transform().angleDegrees()) < 1, "torso turned " + torso.transform());
        int assigned = 0;
        for (int i = 0; i < p[0].size(); i++) {
            assigned += s.label(1, i) > 0 ? 1 : 0;
        }
        assertTrue(assigned >= 0.9 * p[0].size(), assigned + " of " + p[0].size() + " points assigned");
        for (Part part : s.parts()) {
            assertTrue(part.pointsInPose1() >= 15, "part " + part.id() + " has " + part.pointsInPose1() + " points");
        }
    }

    /**
     * The energy method on the same stack (docs/energy.md): the nine parts,
     * the torso still; it finds 7 of the 8 joints (one part is left
     * unlinked, flagged unreliable), which this holds.
     */
    @Test
    void articulatedBody3GivesNineRigidPartsWithTheEnergyMethodToo() {
        PointSet[] p = load("ArticulatedBody3.tif");
        Segmentation s = RigidParts.segment(p[0], p[1], Method.ENERGY, SegmentationOptions.defaults());
        assertEquals(9, s.parts().size());
        assertTrue(s.joints().size() >= 7, s.joints().size() + " joints");
        Part torso = s.parts().get(0);
        assertTrue(Math.abs(torso.transform().angleDegrees()) < 1, "torso turned " + torso.transform());
    }

    /**
     * The same puppet traced without joint circles, and as one continuous
     * hull with feet (thesis 4.2.2): the same nine rigid parts and eight
     * joints.
     */
    @ParameterizedTest
    @ValueSource(strings = {"ArticulatedBody.tif", "ArticulatedObject.tif"})
    void theOtherTracingsOfThePuppetGiveItsNinePartsAndEightJoints(String name) {
        PointSet[] p = load(name);
        Segmentation s = RigidParts.segment(p[0], p[1], Method.FEATURE, SegmentationOptions.defaults());
        assertEquals(9, s.parts().size(), name);
        assertEquals(8, s.joints().size(), name);
        assertTrue(s.reliable(), name + s.confidenceNote());
    }
}
