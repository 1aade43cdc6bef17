package org.rigidparts.eval;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class AdjustedRandTest {
    @Test
    void identicalAndRenamedLabelingsScoreOne() {
        int[] a = {1, 1, 2, 2, 3, 3};
        assertEquals(1.0, AdjustedRand.index(a, a), 1e-12);
        assertEquals(1.0, AdjustedRand.index(a, new int[] {5, 5, 0, 0, 2, 2}), 1e-12);
    }

    @Test
    void knownValue() {
        // Worked example: contingency [[1,1,0],[1,1,1]] ... computed by hand below.
        int[] a = {0, 0, 0, 1, 1, 1};
        int[] b = {0, 0, 1, 1, 2, 2};
        // sum C(n_ij,2) = 1 + 1 = 2; rows: 3 + 3 = 6; cols: 1 + 1 + 1 = 3; C(6,2) = 15
        double expected = (2 - 6 * 3 / 15.0) / (0.5 * (6 + 3) - 6 * 3 / 15.0);
        assertEquals(expected, AdjustedRand.index(a, b), 1e-12);
    }
}
