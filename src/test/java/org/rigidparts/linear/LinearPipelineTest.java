package org.rigidparts.linear;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;
import org.rigidparts.core.InputException;
import org.rigidparts.core.Joint;
import org.rigidparts.core.Part;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.generate.ArticulatedModel;
import org.rigidparts.generate.Ellipse;
import org.rigidparts.generate.HullRenderer;
import org.rigidparts.generate.Pose;
import org.rigidparts.generate.RenderedPose;
import org.rigidparts.generate.Sampling;

class LinearPipelineTest {
    private static ArticulatedModel twoLinks() {
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("two");
        int root = b.root("a", new Ellipse(0, 0, 60, 20, 0));
        b.child("b", root, 70, 0, 0, 12, new Ellipse(60, 0, 50, 16, 0));
        return b.build();
    }

    /**
     * The two-link chain densely sampled in two poses: in the second, turned
     * by 10 degrees and its second link by 45 more.
     */
    private static RenderedPose[] twoLinkPoses() {
        HullRenderer r = new HullRenderer(400, 300);
        java.util.Random rng = new java.util.Random(3);
        RenderedPose p1 = r.render(twoLinks(), new Pose(120, 150, 0, 0, 0), Sampling.DENSE, 0, rng);
        RenderedPose p2 = r.render(twoLinks(), new Pose(140, 140, 10, 0, 45), Sampling.DENSE, 0, rng);
        return new RenderedPose[] {p1, p2};
    }

    @Test
    void twoLinkChainGivesTwoPartsTheirMotionsAndTheJoint() {
        RenderedPose[] poses = twoLinkPoses();
        RenderedPose p1 = poses[0], p2 = poses[1];
        Segmentation s = LinearPipeline.run(p1.points(), p2.points(), SegmentationOptions.defaults());
        assertEquals(2, s.parts().size());
        // the label of each true part is constant up to a few points at the joint
        for (int pose = 1; pose <= 2; pose++) {
            RenderedPose rp = pose == 1 ? p1 : p2;
            int agree = 0;
            int la = s.label(pose, 0);
            for (int i = 0; i < rp.size(); i++) {
                boolean sameTruth = rp.truth(i) == rp.truth(0);
                boolean sameLabel = s.label(pose, i) == la;
                agree += sameTruth == sameLabel ? 1 : 0;
            }
            assertEquals(1.0, agree / (double) rp.size(), 0.03);
        }
        double[] angles = new double[2];
        for (Part p : s.parts()) {
            angles[p.id() - 1] = p.transform().angleDegrees();
        }
        java.util.Arrays.sort(angles);
        assertEquals(10, angles[0], 1.0);
        assertEquals(55, angles[1], 1.0);
        assertEquals(1, s.joints().size());
        Joint j = s.joints().get(0);
        assertEquals(190, j.x1(), 2.0); // the elbow: 70 px right of the root at (120, 150)
        assertEquals(150, j.y1(), 2.0);
    }

    @Test
    void pivotOfTwoMotionsIsTheirCommonFixedPoint() {
        RigidTransform ta = new RigidTransform(0.3, 5, -2);
        RigidTransform rel = RigidTransform.rotationAbout(0.8, 40, 60);
        RigidTransform tb = ta.after(rel.inverse()); // tb^-1 ta = rel
        double[] pivot = JointEstimator.pivot(ta, tb, new double[] {42, 58}, 20);
        assertNotNull(pivot);
        assertEquals(40, pivot[0], 1e-9);
        assertEquals(60, pivot[1], 1e-9);
        assertNull(JointEstimator.pivot(ta, tb, new double[] {100, 100}, 20), "too far from the contact");
        assertNull(JointEstimator.pivot(ta, ta, new double[] {40, 60}, 20), "no relative rotation");
    }

    @Test
    void tooFewPointsIsAnInputError() {
        PointSet few = new PointSet(new double[] {1, 2, 3}, new double[] {1, 1, 1});
        InputException e = assertThrows(InputException.class,
                () -> LinearPipeline.run(few, few, SegmentationOptions.defaults()));
        assertEquals("Pose 1 has 3 points; at least 10 are needed.", e.getMessage());
    }

    @Test
    void twoThreadsGiveTheSameSegmentationAsOne() {
        // a dense puppet: large enough that the tree splits its top nodes side by side
        org.rigidparts.imagej.CaseFiles c = org.rigidparts.imagej.CaseFiles.read(
                new java.io.File(org.rigidparts.TestFiles.testData(), "puppet-arms-dense.tif"));
        SegmentationOptions one = SegmentationOptions.defaults(), two = one.toBuilder().threads(2).build();
        Segmentation a = LinearPipeline.run(c.points(1), c.points(2), one);
        Segmentation b = LinearPipeline.run(c.points(1), c.points(2), two);
        org.junit.jupiter.api.Assertions.assertArrayEquals(a.labels(1), b.labels(1));
        org.junit.jupiter.api.Assertions.assertArrayEquals(a.labels(2), b.labels(2));
        assertEquals(a.parts().size(), b.parts().size());
        for (int k = 0; k < a.parts().size(); k++) {
            RigidTransform ta = a.parts().get(k).transform(), tb = b.parts().get(k).transform();
            assertEquals(ta.angle(), tb.angle(), 0);
            assertEquals(ta.tx(), tb.tx(), 0);
            assertEquals(ta.ty(), tb.ty(), 0);
        }
        assertEquals(a.joints().size(), b.joints().size());
        for (int k = 0; k < a.joints().size(); k++) {
            assertEquals(a.joints().get(k).x1(), b.joints().get(k).x1(), 0);
            assertEquals(a.joints().get(k).y1(), b.joints().get(k).y1(), 0);
        }
    }

    @Test
    void aCancelOnTwoThreadsStopsTheRun() {
        RenderedPose[] poses = twoLinkPoses();
        RenderedPose p1 = poses[0], p2 = poses[1];
        // cancelled once the tree has begun, so that the pool's tasks are the ones that stop
        java.util.concurrent.atomic.AtomicBoolean inTree = new java.util.concurrent.atomic.AtomicBoolean();
        org.rigidparts.core.ProgressListener cancelled = new org.rigidparts.core.ProgressListener() {
            @Override
            public void progress(String stage, double fraction) {
                inTree.compareAndSet(false, "Cluster tree".equals(stage));
            }

            @Override
            public boolean isCancelled() {
                return inTree.get();
            }
        };
        assertThrows(org.rigidparts.core.CancelledException.class, () -> LinearPipeline.run(p1.points(), p2.points(),
                SegmentationOptions.defaults().toBuilder().threads(2).build(), cancelled));
    }
}
