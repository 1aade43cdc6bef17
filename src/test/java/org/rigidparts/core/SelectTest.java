package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.Arrays;
import java.util.Random;
import org.junit.jupiter.api.Test;

class SelectTest {
    @Test
    void everyOrderStatisticMatchesTheSortedArray() {
        Random r = new Random(7);
        for (int trial = 0; trial < 300; trial++) {
            int n = 1 + r.nextInt(60);
            double[] v = new double[n];
            for (int i = 0; i < n; i++) {
                // few distinct values on some trials, so that ties are common
                v[i] = trial % 3 == 0 ? r.nextInt(4) : r.nextGaussian();
            }
            double[] sorted = v.clone();
            Arrays.sort(sorted);
            for (int k = 0; k < n; k++) {
                assertEquals(sorted[k], Select.kth(v.clone(), k), 0.0, "trial " + trial + ", k " + k);
            }
        }
    }

    @Test
    void sortedReversedAndConstantInputs() {
        double[] up = new double[101], down = new double[101], same = new double[101];
        for (int i = 0; i < 101; i++) {
            up[i] = i;
            down[i] = 100 - i;
            same[i] = 2.5;
        }
        assertEquals(50, Select.kth(up, 50), 0.0);
        assertEquals(50, Select.kth(down, 50), 0.0);
        assertEquals(2.5, Select.kth(same, 50), 0.0);
        assertThrows(IllegalArgumentException.class, () -> Select.kth(new double[3], 3));
    }
}
