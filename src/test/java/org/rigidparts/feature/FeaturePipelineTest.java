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

    /**
     * The search from pose 2 (used for results with parts no joint links)
     * relies on the method treating both poses alike: with the poses
     * exchanged it finds the same parts, the joint at its pose-2 place and
     * the inverse motions.
     */
    @Test
    void exchangedPosesGiveTheSamePartsTurnedBack() {
        RenderedPose[] p = poses();
        SegmentationOptions o = SegmentationOptions.defaults();
        Segmentation forward = FeaturePipeline.run(p[0].points(), p[1].points(), o, ProgressListener.NONE);
        Segmentation back = FeaturePipeline.run(p[1].points(), p[0].points(), o, ProgressListener.NONE);
        assertEquals(2, back.parts().size());
        assertEquals(1, back.joints().size());
        Joint j = back.joints().get(0);
        assertEquals(250, j.x2(), 3.0);
        assertEquals(180, j.y2(), 3.0);
        // the body's motion one way is the inverse of the other way's, up to the fits' precision
        org.rigidparts.core.RigidTransform there = largest(forward).transform(), home = largest(back).transform();
        double x = 170, y = 180;
        double mx = there.applyX(x, y), my = there.applyY(x, y);
        assertEquals(x, home.applyX(mx, my), 1.5);
        assertEquals(y, home.applyY(mx, my), 1.5);
    }

    private static org.rigidparts.core.Part largest(Segmentation s) {
        org.rigidparts.core.Part best = null;
        for (org.rigidparts.core.Part q : s.parts()) {
            if (best == null || q.pointsInPose1() > best.pointsInPose1()) {
                best = q;
            }
        }
        return best;
    }

    @Test
    void aDiscoverySeededWithTheLimbFindsTheBodyThroughTheirJoint() {
        RenderedPose[] p = poses();
        org.rigidparts.core.PointSet o1 = p[0].points(), o2 = p[1].points();
        SegmentationOptions options = SegmentationOptions.defaults();
        double r = org.rigidparts.core.Resolution.medianNearestNeighbourDistance(o1);
        double scale = Math.max(org.rigidparts.core.PreparedPair.gyration(o1),
                org.rigidparts.core.PreparedPair.gyration(o2));
        org.rigidparts.core.StageTimer timer = new org.rigidparts.core.StageTimer(ProgressListener.NONE);
        Descriptors d1 = Descriptors.compute(o1, options, r, scale, timer, 0);
        Descriptors d2 = Descriptors.compute(o2, options, r, scale, timer, 0);
        // the limb turns from 0 to 75 degrees about its joint, which moves from j1 to j2
        double[] j1 = p[0].joints()[0], j2 = p[1].joints()[0];
        double a = Math.toRadians(75), c = Math.cos(a), sn = Math.sin(a);
        org.rigidparts.core.RigidTransform limb = new org.rigidparts.core.RigidTransform(a,
                j2[0] - (c * j1[0] - sn * j1[1]), j2[1] - (sn * j1[0] + c * j1[1]));
        org.rigidparts.core.IntList l1 = new org.rigidparts.core.IntList(), l2 = new org.rigidparts.core.IntList();
        int body1 = 0;
        for (int i = 0; i < p[0].size(); i++) {
            if (p[0].truth(i) == 2) {
                l1.add(i);
            } else if (p[0].truth(i) == 1) {
                body1++;
            }
        }
        for (int j = 0; j < p[1].size(); j++) {
            if (p[1].truth(j) == 2) {
                l2.add(j);
            }
        }
        IterativeSegmentation run = new IterativeSegmentation(o1, o2, d1, d2, options, r, scale,
                new FeatureDiagnostics(), timer).seededWith(l1.toArray(), l2.toArray(), limb);
        java.util.List<DetectedPart> parts = run.run();
        assertTrue(parts.size() >= 2, parts.size() + " parts");
        assertEquals(limb, parts.get(0).motion, "the seed is the first part");
        // the body is found by joint rotation from the limb, not by RANSAC
        DetectedPart body = parts.get(1);
        assertEquals(1, body.parent);
        int right = 0;
        for (int i : body.members1) {
            right += p[0].truth(i) == 1 ? 1 : 0;
        }
        assertTrue(right >= 0.8 * body1, right + " of the body's " + body1 + " pose-1 points");
        assertEquals(25, Math.toDegrees(body.motion.angle()), 2.0);
    }

    @Test
    void reseedingSideBySideGivesTheSameResultAsOneThread() {
        // a result that starts unreliable, so that the search runs again from its parts
        Segmentation b = sameOnThreads("puppet-near-traced.tif", 2);
        assertTrue(b.stageMillis().get("Reseeding") > 0, b.stageMillis().toString());
    }

    @Test
    void runnersUpSideBySideGiveTheSameResultAsOneThread() {
        Segmentation b = sameOnThreads("puppet-rotated-traced.tif", 3);
        assertTrue(b.stageMillis().containsKey("Runners-up, 3 threads"), b.stageMillis().toString());
    }

    /** Runs a test-data case on one thread and on {@code threads}, checks both agree, returns the latter. */
    private static Segmentation sameOnThreads(String file, int threads) {
        org.rigidparts.imagej.CaseFiles c = org.rigidparts.imagej.CaseFiles.read(
                new java.io.File(org.rigidparts.TestFiles.testData(), file));
        SegmentationOptions one = SegmentationOptions.defaults(), more = one.toBuilder().threads(threads).build();
        Segmentation a = FeaturePipeline.run(c.points(1), c.points(2), one, ProgressListener.NONE);
        Segmentation b = FeaturePipeline.run(c.points(1), c.points(2), more, ProgressListener.NONE);
        assertArrayEquals(a.labels(1), b.labels(1));
        assertArrayEquals(a.labels(2), b.labels(2));
        assertEquals(a.parts().size(), b.parts().size());
        for (int k = 0; k < a.parts().size(); k++) {
            assertEquals(a.parts().get(k).transform().angle(), b.parts().get(k).transform().angle(), 0);
        }
        assertEquals(a.joints().size(), b.joints().size());
        return b;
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
