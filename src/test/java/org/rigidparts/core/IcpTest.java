package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class IcpTest {
    /** Points along an egg-shaped curve. */
    private static PointSet ellipse(double a, double b, int n) {
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            double t = 2 * Math.PI * i / n;
            x[i] = 200 + a * Math.cos(t);
            y[i] = 150 + b * Math.sin(t) + 0.3 * a * Math.cos(t) * Math.cos(t);
        }
        return new PointSet(x, y);
    }

    /**
     * Point-to-point ICP stops in a local minimum when the samples of the two
     * sets are offset along the curve; with dense samples (about 0.4 px apart)
     * that bias is small.
     */
    @Test
    void recoversASmallRigidMotionFromTheIdentity() {
        PointSet a = ellipse(80, 30, 1000);
        RigidTransform truth = RigidTransform.rotationAbout(Math.toRadians(8), 200, 150)
                .after(new RigidTransform(0, 0, 0));
        PointSet b = a.transformed(new RigidTransform(truth.angle(), truth.tx() + 4, truth.ty() - 3));
        Icp.Result r = new Icp(100).register(a, b, RigidTransform.IDENTITY);
        assertEquals(8, r.transform().angleDegrees(), 0.25);
        assertTrue(r.symmetricError() < 0.1, "error " + r.symmetricError());
    }

    @Test
    void aMotionAloneIsTheMotionOfAFullRegistration() {
        // the feature pipeline's patch hypotheses and RANSAC polish never read the errors
        PointSet whole = ellipse(80, 30, 400);
        RigidTransform turn = RigidTransform.rotationAbout(Math.toRadians(20), 200, 150);
        PointSet moved = whole.transformed(new RigidTransform(turn.angle(), turn.tx() + 6, turn.ty() - 4));
        RigidTransform near = RigidTransform.rotationAbout(Math.toRadians(17), 200, 150);
        RigidTransform guess = new RigidTransform(near.angle(), near.tx() + 4, near.ty() - 2);
        Icp icp = new Icp(30);
        RigidTransform full = icp.register(whole, moved, guess).transform();
        RigidTransform alone = icp.align(whole, new KdTree(moved), guess);
        assertEquals(full.angle(), alone.angle(), 0.0);
        assertEquals(full.tx(), alone.tx(), 0.0);
        assertEquals(full.ty(), alone.ty(), 0.0);
        assertEquals(20, alone.angleDegrees(), 0.5);
    }

    @Test
    void trimmedErrorIgnoresAFewOutliers() {
        PointSet a = ellipse(80, 30, 100);
        double[] x = a.xs(), y = a.ys();
        for (int i = 0; i < 5; i++) {
            y[i] += 300; // five points that moved with some other part
        }
        PointSet b = new PointSet(x, y);
        double plain = new Icp(20).register(a, b, RigidTransform.IDENTITY).symmetricError();
        double trimmed = new Icp(20, 0.1).register(a, b, RigidTransform.IDENTITY).symmetricError();
        assertTrue(plain > 1000, "plain " + plain);
        assertTrue(trimmed < 1, "trimmed " + trimmed);
    }

    @Test
    void aRegistrationThatMustBeatAnErrorSkipsOnlyTheBackwardErrorAndOnlyWhenItLoses() {
        Random r = new Random(11);
        int n = 80;
        double[] x = new double[n], y = new double[n];
        for (int i = 0; i < n; i++) {
            double a = 2 * Math.PI * i / n;
            x[i] = 50 * Math.cos(a) + r.nextGaussian();
            y[i] = 20 * Math.sin(a) + r.nextGaussian();
        }
        PointSet src = new PointSet(x, y);
        PointSet dst = src.transformed(new RigidTransform(0.2, 3, -2));
        KdTree tree = new KdTree(dst);
        Icp icp = new Icp(50);
        Icp.Result full = icp.register(src, dst, tree, RigidTransform.IDENTITY);
        Icp.Result loses = icp.register(src, dst, tree, RigidTransform.IDENTITY, full.forwardError());
        Icp.Result wins = icp.register(src, dst, tree, RigidTransform.IDENTITY, full.forwardError() * 2 + 1);
        assertEquals(full.forwardError(), loses.forwardError(), 0.0);
        assertEquals(full.transform().angle(), loses.transform().angle(), 0.0);
        assertEquals(Double.POSITIVE_INFINITY, loses.backwardError());
        assertEquals(full.backwardError(), wins.backwardError(), 0.0);
        assertEquals(full.symmetricError(), wins.symmetricError(), 0.0);
        // measured afterwards, the backward error is the one measured at once
        Icp.Result later = icp.withBackward(loses, src, dst);
        assertEquals(full.backwardError(), later.backwardError(), 0.0);
        assertEquals(full.forwardError(), later.forwardError(), 0.0);
        assertEquals(full.iterations(), later.iterations());
        assertEquals(full.transform().tx(), later.transform().tx(), 0.0);
    }

    /** A registration heading for a match never gives up on it: the same result as with no level at all. */
    @Test
    void aRegistrationThatReachesTheGiveUpLevelIsNotCutShort() {
        PointSet src = ellipse(60, 25, 120);
        PointSet dst = src.transformed(new RigidTransform(0.15, 4, -3));
        KdTree tree = new KdTree(dst);
        Icp icp = new Icp(50, 0.1);
        Icp.Result full = icp.register(src, dst, tree, RigidTransform.IDENTITY);
        Icp.Result level = icp.register(src, dst, tree, RigidTransform.IDENTITY, Double.POSITIVE_INFINITY, 5.0);
        assertTrue(full.symmetricError() < 5.0, "error " + full.symmetricError());
        assertFalse(level.gaveUp());
        assertEquals(full.iterations(), level.iterations());
        assertEquals(full.transform().angle(), level.transform().angle(), 0.0);
        assertEquals(full.symmetricError(), level.symmetricError(), 0.0);
    }

    /**
     * Two limbs at a new angle cannot be put on each other by one motion:
     * the registration gives up after a few of the rounds it would have
     * crept on, and still reports no match.
     */
    @Test
    void aRegistrationThatCannotMatchGivesUpEarlyAndStillFailsToMatch() {
        int n = 400;
        double[] x = new double[n], y = new double[n], bx = new double[n], by = new double[n];
        double bend = Math.toRadians(70);
        for (int i = 0; i < n; i++) {
            double s = i < n / 2 ? i : i - n / 2; // arm position along its length
            double side = (i % 2 == 0 ? 1 : -1) * 4; // the two sides of an arm's hull
            if (i < n / 2) {
                x[i] = -s;
                y[i] = side;
            } else {
                x[i] = s * Math.cos(0.3);
                y[i] = s * Math.sin(0.3) + side;
            }
            bx[i] = x[i];
            by[i] = y[i];
            if (i >= n / 2) { // the second arm turns about the joint at the origin
                bx[i] = x[i] * Math.cos(bend) - y[i] * Math.sin(bend);
                by[i] = x[i] * Math.sin(bend) + y[i] * Math.cos(bend);
            }
        }
        PointSet src = new PointSet(x, y);
        PointSet dst = new PointSet(bx, by);
        KdTree tree = new KdTree(dst);
        Icp icp = new Icp(50, 0.1);
        double tau = 4;
        Icp.Result full = icp.register(src, dst, tree, RigidTransform.IDENTITY);
        Icp.Result level = icp.register(src, dst, tree, RigidTransform.IDENTITY, Double.POSITIVE_INFINITY, tau);
        assertTrue(full.symmetricError() > tau, "full error " + full.symmetricError());
        assertTrue(level.symmetricError() > tau, "error " + level.symmetricError());
        assertTrue(level.gaveUp());
        assertTrue(level.iterations() <= full.iterations() / 4, level.iterations() + " of " + full.iterations());
        // settled on a sample, the motion is close to where the full rounds crept
        assertEquals(full.transform().angleDegrees(), level.transform().angleDegrees(), 1.0);
    }
}
