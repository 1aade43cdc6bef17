package org.rigidparts.core;

/** Order statistics without a full sort. */
public final class Select {
    private Select() {
    }

    /**
     * The value that {@code values[k]} would hold once sorted ascending, in
     * expected linear time; reorders {@code values}. NaN counts as the
     * largest value, as in {@link java.util.Arrays#sort(double[])}.
     */
    public static double kth(double[] values, int k) {
        if (k < 0 || k >= values.length) {
            throw new IllegalArgumentException("k out of range: " + k + " of " + values.length);
        }
        int lo = 0, hi = values.length - 1;
        while (hi > lo) {
            // median of three as the pivot keeps sorted and reversed input linear
            int mid = (lo + hi) >>> 1;
            double a = values[lo], b = values[mid], c = values[hi];
            double pivot = less(a, b) ? (less(b, c) ? b : (less(a, c) ? c : a)) : (less(a, c) ? a : (less(b, c) ? c : b));
            int i = lo, j = hi;
            while (i <= j) {
                while (less(values[i], pivot)) {
                    i++;
                }
                while (less(pivot, values[j])) {
                    j--;
                }
                if (i <= j) {
                    double t = values[i];
                    values[i] = values[j];
                    values[j] = t;
                    i++;
                    j--;
                }
            }
            // now values[lo..j] <= pivot <= values[i..hi], and values between j and i equal the pivot
            if (k <= j) {
                hi = j;
            } else if (k >= i) {
                lo = i;
            } else {
                return values[k];
            }
        }
        return values[k];
    }

    /** The order of Double.compare, NaN last (-0.0 before 0.0 does not change a selected value's magnitude). */
    private static boolean less(double a, double b) {
        return Double.compare(a, b) < 0;
    }
}
