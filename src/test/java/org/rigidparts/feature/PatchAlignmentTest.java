package org.rigidparts.feature;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

class PatchAlignmentTest {
    @Test
    void findsAKnownMotionWithoutAnyDescriptorMatch() {
        PointSet p = Shapes.blob(400);
        RigidTransform truth = new RigidTransform(Math.toRadians(-117), 240, 35);
        PointSet q = Shapes.moved(p, truth);
        int[] all = new int[p.size()];
        for (int i = 0; i < all.length; i++) {
            all[i] = i;
        }
        Subset src = new Subset(p, all, 3), dst = new Subset(q, all, 3);
        List<RigidTransform> hyp = new PatchAlignment(40, 2, 3).hypotheses(src, tangents(p), dst, tangents(q));
        assertTrue(!hyp.isEmpty());
        double best = Double.POSITIVE_INFINITY;
        for (RigidTransform t : hyp) {
            double worst = 0;
            for (int i = 0; i < p.size(); i += 10) {
                worst = Math.max(worst, Math.hypot(t.applyX(p.x(i), p.y(i)) - q.x(i), t.applyY(p.x(i), p.y(i)) - q.y(i)));
            }
            best = Math.min(best, worst);
        }
        assertTrue(best < 1.5, "closest hypothesis is off by " + best + " px");
    }

    @Test
    void spreadSeedsAreFarApart() {
        PointSet p = Shapes.blob(400);
        int[] s = PatchAlignment.spread(p, 8);
        assertEquals(8, s.length);
        for (int a = 0; a < s.length; a++) {
            for (int b = a + 1; b < s.length; b++) {
                assertTrue(Math.hypot(p.x(s[a]) - p.x(s[b]), p.y(s[a]) - p.y(s[b])) > 30);
            }
        }
    }

    /** Tangent angle of a closed curve by central differences. */
    private static double[] tangents(PointSet p) {
        int n = p.size();
        double[] t = new double[n];
        for (int i = 0; i < n; i++) {
            int a = (i + n - 1) % n, b = (i + 1) % n;
            t[i] = Math.atan2(p.y(b) - p.y(a), p.x(b) - p.x(a));
        }
        return t;
    }
}
