package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.refine.GlobalRefinement;

/**
 * One rigid bar that did not move, every px of its outline a point. A second
 * "part" slides a stretch of the straight top side along itself: its points
 * stay on the curve, so the refinement cannot tell it from the bar and keeps
 * it, although it explains nothing the bar does not.
 */
class PartPruningTest {
    private static PointSet bar() {
        List<double[]> pts = new ArrayList<>();
        for (int x = 0; x < 200; x++) {
            pts.add(new double[] {x, -10});
            pts.add(new double[] {x, 10});
        }
        for (int y = -9; y <= 9; y++) {
            pts.add(new double[] {0, y});
            pts.add(new double[] {199, y});
        }
        double[] xs = new double[pts.size()], ys = new double[pts.size()];
        for (int i = 0; i < xs.length; i++) {
            xs[i] = pts.get(i)[0];
            ys[i] = pts.get(i)[1];
        }
        return new PointSet(xs, ys);
    }

    @Test
    void aPartThatExplainsNothingNewIsRemoved() {
        PointSet p = bar();
        GlobalRefinement g = new GlobalRefinement(p, p, 1.5, 2.0, 3.0, 0.5, 10, 10, 10, 0);
        RigidTransform slide = new RigidTransform(0, 30, 0);
        int[] l1 = new int[p.size()], l2 = new int[p.size()];
        for (int i = 0; i < p.size(); i++) {
            boolean top = p.y(i) == -10;
            l1[i] = top && p.x(i) >= 60 && p.x(i) < 100 ? 2 : 1;
            l2[i] = top && p.x(i) >= 90 && p.x(i) < 130 ? 2 : 1;
        }
        GlobalRefinement.Result found = g.refine(l1, l2, new RigidTransform[] {null, RigidTransform.IDENTITY, slide});
        assertEquals(2, found.partCount(), "the refinement alone keeps the sliding part");

        GlobalRefinement.Result pruned = PartPruning.pruned(found, f -> f.labels1, f -> f.partCount(),
                f -> f.energy, (f, drop) -> {
                    int[] a = f.labels1.clone(), b = f.labels2.clone();
                    for (int i = 0; i < a.length; i++) {
                        a[i] = drop[a[i]] ? 0 : 1;
                        b[i] = drop[b[i]] ? 0 : 1;
                    }
                    return g.refine(a, b, new RigidTransform[] {null, f.motions[drop[1] ? 2 : 1]});
                });
        assertEquals(1, pruned.partCount());
        assertTrue(pruned.energy < found.energy);
        RigidTransform m = pruned.motions[1];
        assertEquals(0, m.angle(), 1e-3);
        assertEquals(0, Math.hypot(m.tx(), m.ty()), 0.1, "the bar's own motion stays, within a tenth of a px");
        assertTrue(pruned.explained > 0.999);
    }

    @Test
    void aPartThatPaysForItselfStays() {
        PointSet p1 = bar();
        // the right half turns by 30 degrees about x = 100 in pose 2: two real parts
        RigidTransform turn = RigidTransform.rotationAbout(Math.toRadians(30), 100, 0);
        double[] x2 = new double[p1.size()], y2 = new double[p1.size()];
        int[] l = new int[p1.size()];
        for (int i = 0; i < p1.size(); i++) {
            l[i] = p1.x(i) < 100 ? 1 : 2;
            RigidTransform m = l[i] == 1 ? RigidTransform.IDENTITY : turn;
            x2[i] = m.applyX(p1.x(i), p1.y(i));
            y2[i] = m.applyY(p1.x(i), p1.y(i));
        }
        PointSet p2 = new PointSet(x2, y2);
        GlobalRefinement g = new GlobalRefinement(p1, p2, 1.5, 2.0, 3.0, 0.5, 10, 10, 10, 0);
        GlobalRefinement.Result found = g.refine(l, l.clone(), new RigidTransform[] {null, RigidTransform.IDENTITY, turn});
        int[] calls = {0};
        GlobalRefinement.Result pruned = PartPruning.pruned(found, f -> f.labels1, f -> f.partCount(),
                f -> f.energy, (f, drop) -> {
                    calls[0]++;
                    int keep = drop[1] ? 2 : 1;
                    int[] a = new int[f.labels1.length], b = new int[f.labels2.length];
                    java.util.Arrays.fill(a, 1);
                    java.util.Arrays.fill(b, 1);
                    return g.refine(a, b, new RigidTransform[] {null, f.motions[keep]});
                });
        assertEquals(2, pruned.partCount());
        assertEquals(found.energy, pruned.energy, 0.0);
    }
}
