package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import java.util.Arrays;
import org.rigidparts.core.Joint;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.eval.Evaluator;
import org.rigidparts.eval.GroundTruth;
import org.rigidparts.eval.Score;
import org.rigidparts.eval.TrueJoint;
import org.rigidparts.generate.ArticulatedModel;
import org.rigidparts.generate.Ellipse;
import org.rigidparts.generate.HullRenderer;
import org.rigidparts.generate.Pose;
import org.rigidparts.generate.RenderedPose;
import org.rigidparts.generate.Sampling;

class FeaturePipelineTest {
    private static ArticulatedModel arm() {
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("arm");
        int root = b.root("body", new Ellipse(0, 0, 70, 35, 0), Ellipse.circle(-60, 30, 20));
        b.child("limb", root, 80, 0, 0, 12, new Ellipse(55, 0, 48, 14, 0));
        return b.build();
    }

    private static RenderedPose[] poses() {
        HullRenderer r = new HullRenderer(420, 360);
        Random rng = new Random(5);
        return new RenderedPose[] {r.render(arm(), new Pose(170, 180, 0, 0, 0), Sampling.DENSE, 0, rng),
            r.render(arm(), new Pose(190, 170, 25, 0, 50), Sampling.DENSE, 0, rng)};
    }

    @Test
    void bodyAndLimbWithTheirJoint() {
        RenderedPose[] p = poses();
        Segmentation s = FeaturePipeline.run(p[0].points(), p[1].points(), SegmentationOptions.defaults(),
                ProgressListener.NONE);
        assertEquals(2, s.parts().size());
        int[] t1 = new int[p[0].size()], t2 = new int[p[1].size()];
        for (int i = 0; i < t1.length; i++) {
            t1[i] = p[0].truth(i);
        }
        for (int i = 0; i < t2.length; i++) {
            t2[i] = p[1].truth(i);
        }
        double[] j1 = p[0].joints()[0], j2 = p[1].joints()[0];
        GroundTruth truth = new GroundTruth(t1, t2,
                Arrays.asList(new TrueJoint(1, 2, j1[0], j1[1], j2[0], j2[1], j1[2])));
        Score score = Evaluator.evaluate("arm", s, truth);
        assertTrue(score.accuracy() >= 0.96, "accuracy " + score.accuracy()); // measured 0.962
        assertEquals(1, s.joints().size());
        Joint j = s.joints().get(0);
        assertEquals(250, j.x1(), 3.0); // the joint: 80 px right of the root at (170, 180)
        assertEquals(180, j.y1(), 3.0);
    }

    @Test
    void runnersUpSideBySideGiveTheSameResultAsOneThread() {
        org.rigidparts.imagej.CaseFiles c = org.rigidparts.imagej.CaseFiles.read(
                new java.io.File(org.rigidparts.TestFiles.testData(), "puppet-rotated-traced.tif"));
        SegmentationOptions one = SegmentationOptions.defaults(), three = one.toBuilder().threads(3).build();
        Segmentation a = FeaturePipeline.run(c.points(1), c.points(2), one, ProgressListener.NONE);
        Segmentation b = FeaturePipeline.run(c.points(1), c.points(2), three, ProgressListener.NONE);
        assertArrayEquals(a.labels(1), b.labels(1));
        assertArrayEquals(a.labels(2), b.labels(2));
        assertEquals(a.parts().size(), b.parts().size());
        for (int k = 0; k < a.parts().size(); k++) {
            assertEquals(a.parts().get(k).transform().angle(), b.parts().get(k).transform().angle(), 0);
        }
        assertEquals(a.joints().size(), b.joints().size());
        assertTrue(b.stageMillis().containsKey("Runners-up, 3 threads"), b.stageMillis().toString());
    }

    @Test
    void sameInputAndSeedGiveIdenticalOutput() {
        RenderedPose[] p = poses();
        SegmentationOptions o = SegmentationOptions.builder().seed(42).build();
        Segmentation a = FeaturePipeline.run(p[0].points(), p[1].points(), o, ProgressListener.NONE);
        Segmentation b = FeaturePipeline.run(p[0].points(), p[1].points(), o, ProgressListener.NONE);
        assertArrayEquals(a.labels(1), b.labels(1));
        assertArrayEquals(a.labels(2), b.labels(2));
        for (int k = 0; k < a.parts().size(); k++) {
            assertEquals(a.parts().get(k).transform().angle(), b.parts().get(k).transform().angle(), 0);
            assertEquals(a.parts().get(k).transform().tx(), b.parts().get(k).transform().tx(), 0);
        }
    }
}
