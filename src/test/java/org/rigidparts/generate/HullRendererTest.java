package org.rigidparts.generate;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.Resolution;

class HullRendererTest {
    private static ArticulatedModel disc() {
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("disc");
        b.root("disc", Ellipse.circle(0, 0, 50));
        return b.build();
    }

    @Test
    void denseHullOfADiscIsItsBoundary() {
        RenderedPose p = new HullRenderer(200, 200).render(disc(), new Pose(100, 100, 0), Sampling.DENSE, 0,
                new Random(1));
        // an 8-connected circle of radius 50 has about 4 * 50 * sqrt(2) boundary pixels
        assertEquals(283, p.size(), 15);
        for (int i = 0; i < p.size(); i++) {
            double r = Math.hypot(p.x(i) - 100, p.y(i) - 100);
            assertTrue(r > 48.5 && r <= 50.01, "radius " + r);
            assertEquals(1, p.truth(i));
        }
        assertEquals(1.0, Resolution.medianNearestNeighbourDistance(p.points()), 1e-9);
    }

    @Test
    void tracedHullIsSampledEverySevenToTenPixels() {
        RenderedPose p = new HullRenderer(200, 200).render(disc(), new Pose(100, 100, 0), Sampling.TRACED, 0,
                new Random(1));
        double perimeter = 2 * Math.PI * 50;
        assertTrue(p.size() >= perimeter / 10 - 1 && p.size() <= perimeter / 7 + 1, "points " + p.size());
        double r = Resolution.medianNearestNeighbourDistance(p.points());
        assertTrue(r >= 6 && r <= 10.5, "resolution " + r);
    }

    @Test
    void sparseHullIsSampledEveryThreeToSixPixels() {
        RenderedPose p = new HullRenderer(200, 200).render(disc(), new Pose(100, 100, 0), Sampling.SPARSE, 0,
                new Random(1));
        double perimeter = 2 * Math.PI * 50;
        assertTrue(p.size() >= perimeter / 6 - 1 && p.size() <= perimeter / 3 + 1, "points " + p.size());
        double r = Resolution.medianNearestNeighbourDistance(p.points());
        assertTrue(r >= 2.5 && r <= 6.5, "resolution " + r);
    }

    @Test
    void specksAreLabelledNoise() {
        RenderedPose p = new HullRenderer(300, 300).render(disc(), new Pose(150, 150, 0), Sampling.TRACED, 4,
                new Random(2));
        int noise = 0;
        for (int i = 0; i < p.size(); i++) {
            noise += p.truth(i) == 0 ? 1 : 0;
        }
        assertEquals(4, noise);
    }

    @Test
    void forwardKinematicsPlacesTheJoints() {
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("arm");
        int root = b.root("upper", new Ellipse(30, 0, 30, 8, 0));
        b.child("lower", root, 60, 0, 0, 8, new Ellipse(30, 0, 30, 8, 0));
        double[][] j = HullRenderer.joints(b.build(), new Pose(10, 20, 90, 0, 0));
        assertEquals(10, j[0][0], 1e-9);
        assertEquals(80, j[0][1], 1e-9);
    }
}
