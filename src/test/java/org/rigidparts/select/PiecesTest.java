package org.rigidparts.select;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import org.rigidparts.core.PointSet;

/** Pieces counted on short horizontal strokes, 1 px apart along each, at a limb width of 10 px. */
class PiecesTest {
    private static final double WIDTH = 10;

    /** Strokes of {@code length} points starting at the given x, all at y = 0. */
    private static PointSet strokes(int length, int... starts) {
        double[] x = new double[length * starts.length], y = new double[x.length];
        for (int s = 0; s < starts.length; s++) {
            for (int k = 0; k < length; k++) {
                x[s * length + k] = starts[s] + k;
            }
        }
        return new PointSet(x, y);
    }

    private static int[] labelled(int n1, int n2, int label) {
        int[] out = new int[n1 + n2];
        java.util.Arrays.fill(out, label);
        return out;
    }

    @Test
    void strokesFarApartArePiecesAndAGapUnderALimbWidthIsNot() {
        PointSet far = strokes(20, 0, 100), near = strokes(20, 0, 25);
        Pieces apart = new Pieces(far, far, WIDTH, 5, 5);
        int[] one = labelled(40, 40, 1);
        assertEquals(1, apart.extraOf(one, 1));
        assertEquals(1, apart.extra(one, 2));
        assertEquals(2, apart.pose1Pieces(one, 1).length);
        Pieces close = new Pieces(near, near, WIDTH, 5, 5);
        assertEquals(0, close.extraOf(one, 1), "a gap of 6 px is within a limb's width");
    }

    @Test
    void aLabelIsAsManyPartsAsItHasPiecesInThePoseWithFewer() {
        // pose 1 shows two strokes far apart, pose 2 one stroke of the same points
        PointSet two = strokes(20, 0, 100), one = strokes(40, 0);
        Pieces p = new Pieces(two, one, WIDTH, 5, 5);
        assertEquals(0, p.extraOf(labelled(40, 40, 1), 1));
    }

    @Test
    void piecesTooSmallForAPartDoNotCount() {
        PointSet far = strokes(20, 0, 100);
        Pieces p = new Pieces(far, far, WIDTH, 25, 25);
        assertEquals(0, p.extraOf(labelled(40, 40, 1), 1));
        assertEquals(0, p.pose1Pieces(labelled(40, 40, 1), 1).length);
    }

    @Test
    void twoLabelsAreCountedAsOneWhenAMergeIsPriced() {
        PointSet far = strokes(20, 0, 100);
        Pieces p = new Pieces(far, far, WIDTH, 5, 5);
        int[] label = new int[80];
        for (int i = 0; i < 80; i++) {
            label[i] = i % 40 < 20 ? 1 : 2;
        }
        assertEquals(0, p.extra(label, 3));
        assertEquals(1, p.extraOf(label, 1, 2), "the two strokes under one motion are two parts");
    }
}
