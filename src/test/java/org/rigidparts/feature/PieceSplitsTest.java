package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.CurveDistance;
import org.rigidparts.core.Icp;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

/**
 * Two bars side by side, 30 px apart, that turned by 6 and -5 degrees
 * about their upper ends and were labelled as one part: the split gives each
 * bar its own motion. A part in one piece is left alone.
 */
class PieceSplitsTest {
    private static final double SPACING = 1.0;

    /** The outline of an upright 12 x 120 bar with its upper left corner at (x0, 0), one point per pixel. */
    private static void bar(double x0, double[] x, double[] y, int[] label, int[] n, int id) {
        for (double t = 0; t < 120; t += SPACING) {
            add(x0, t, x, y, label, n, id);
            add(x0 + 12, t, x, y, label, n, id);
        }
        for (double s = 1; s < 12; s += SPACING) {
            add(x0 + s, 0, x, y, label, n, id);
            add(x0 + s, 120, x, y, label, n, id);
        }
    }

    private static void add(double px, double py, double[] x, double[] y, int[] label, int[] n, int id) {
        x[n[0]] = px;
        y[n[0]] = py;
        label[n[0]++] = id;
    }

    @Test
    void aPartOfTwoPiecesApartGetsAMotionPerPiece() {
        double[] x = new double[1000], y = new double[1000];
        int[] bar = new int[1000], n = {0};
        bar(0, x, y, bar, n, 1);
        bar(42, x, y, bar, n, 2);
        RigidTransform[] truth = {null, RigidTransform.rotationAbout(Math.toRadians(6), 6, 0),
                RigidTransform.rotationAbout(Math.toRadians(-5), 48, 0)};
        double[] x2 = new double[n[0]], y2 = new double[n[0]];
        for (int i = 0; i < n[0]; i++) {
            x2[i] = truth[bar[i]].applyX(x[i], y[i]);
            y2[i] = truth[bar[i]].applyY(x[i], y[i]);
        }
        PointSet p1 = new PointSet(java.util.Arrays.copyOf(x, n[0]), java.util.Arrays.copyOf(y, n[0]));
        PointSet p2 = new PointSet(x2, y2);
        int[] one = new int[n[0]];
        java.util.Arrays.fill(one, 1);
        RigidTransform[] merged = {null, RigidTransform.IDENTITY};
        double tau = 2.0;
        PieceSplits splits = new PieceSplits(p1, p2, tau, 3.0, 4.0, 20, new Icp(50));

        List<PieceSplits.Proposal> props = splits.propose(one, one, merged);

        assertEquals(1, props.size());
        PieceSplits.Proposal prop = props.get(0);
        assertEquals(2, prop.pieces.size());
        assertTrue(prop.gain > 0, "the pieces' own motions explain them better");
        CurveDistance target = new CurveDistance(p2, 3.0);
        for (int p = 0; p < 2; p++) {
            int[] members = prop.pieces.get(p);
            int id = bar[members[0]];
            assertEquals(n[0] / 2, members.length);
            RigidTransform m = prop.motions.get(p);
            for (int i : members) {
                assertEquals(id, bar[i], "a piece holds one bar");
                assertTrue(target.distance(m.applyX(p1.x(i), p1.y(i)), m.applyY(p1.x(i), p1.y(i))) < 0.5);
            }
            assertEquals(truth[id].angleDegrees(), m.angleDegrees(), 0.5);
        }
    }

    @Test
    void aPartInOnePieceIsNotSplit() {
        double[] x = new double[1000], y = new double[1000];
        int[] bar = new int[1000], n = {0};
        bar(0, x, y, bar, n, 1);
        PointSet p1 = new PointSet(java.util.Arrays.copyOf(x, n[0]), java.util.Arrays.copyOf(y, n[0]));
        PointSet p2 = p1.transformed(RigidTransform.rotationAbout(Math.toRadians(20), 6, 0));
        int[] one = new int[n[0]];
        java.util.Arrays.fill(one, 1);
        PieceSplits splits = new PieceSplits(p1, p2, 2.0, 3.0, 4.0, 20, new Icp(50));
        assertTrue(splits.propose(one, one, new RigidTransform[] {null, RigidTransform.IDENTITY}).isEmpty());
    }
}
