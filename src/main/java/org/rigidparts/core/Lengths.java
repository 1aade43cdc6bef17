package org.rigidparts.core;

/**
 * {@link Math#hypot} made cheap where it can be. Points that come from
 * pixels lie on whole coordinates, so the stages that measure the
 * distances between them (neighbourhoods, RANSAC's samples) ask for the
 * length of whole-numbered offsets thousands of times per pair; there
 * hypot's careful algorithm, several times dearer than a square root, is
 * not needed.
 */
public final class Lengths {
    /** Offsets up to this size have squares whose sum a double holds exactly. */
    private static final double EXACT_LIMIT = 1 << 26;

    private Lengths() {
    }

    /**
     * The same number as {@code Math.hypot(dx, dy)}. For whole dx and dy
     * below 2^26 the sum of their squares is exact, and its correctly
     * rounded square root is what hypot returns there (LengthsTest checks
     * every pair up to 600 and a million more); other offsets go to hypot.
     */
    public static double of(double dx, double dy) {
        double ax = Math.abs(dx), ay = Math.abs(dy);
        if (ax < EXACT_LIMIT && ay < EXACT_LIMIT && ax == Math.rint(ax) && ay == Math.rint(ay)) {
            return Math.sqrt(ax * ax + ay * ay);
        }
        return Math.hypot(dx, dy);
    }
}
