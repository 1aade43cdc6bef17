package org.rigidparts.generate;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.rigidparts.core.CurveDistance;
import org.rigidparts.core.IntList;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Resolution;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.eval.GroundTruth;

/**
 * The generator's true motions are the parts' motions: each carries a
 * part's pose-1 hull points onto its own pose-2 hull points, to within the
 * pixel rounding of both poses, for at least a quarter of them (a part's
 * points hidden by another part in one pose have no partner in the other).
 */
class TrueMotionsTest {
    @ParameterizedTest
    // plain samplings, dense and traced: widened lines give the lowest label where two parts meet,
    // and wobble moves the points, so those would measure the style, not the motion
    @ValueSource(ints = {0, 7, 15, 16, 24, 29, 35, 42})
    void eachTrueMotionCarriesItsPartOntoItself(int index) {
        GeneratedCase g = CaseGenerator.generate(Splits.spec(Splits.Split.TUNE, index));
        GroundTruth truth = g.truth();
        RigidTransform[] motions = g.trueMotions();
        PointSet p1 = g.pose(1).points(), p2 = g.pose(2).points();
        int[] l1 = truth.labels(1), l2 = truth.labels(2);
        for (int k = 1; k < motions.length; k++) {
            int[] a = IntList.indicesOf(l1, k), b = IntList.indicesOf(l2, k);
            if (a.length < 10 || b.length < 10) {
                continue;
            }
            PointSet own2 = p2.subset(b);
            CurveDistance curve = new CurveDistance(own2, 3 * Math.max(1, Resolution.medianNearestNeighbourDistance(own2)));
            double[] d = new double[a.length];
            for (int n = 0; n < a.length; n++) {
                double x = p1.x(a[n]), y = p1.y(a[n]);
                double mx = motions[k].applyX(x, y), my = motions[k].applyY(x, y);
                d[n] = curve.distance(mx, my);
            }
            Arrays.sort(d);
            String what = g.spec().name() + " part " + k;
            // a hull point sits within half a pixel's diagonal (0.71 px) of the true edge in each pose
            assertTrue(d[d.length / 4] <= 1.42, what + ": lower quartile " + d[d.length / 4] + " median " + d[d.length / 2]);
        }
    }
}
