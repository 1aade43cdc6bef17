package org.rigidparts.render;

/**
 * Categorical part colours, readable on white and for colour-blind viewers:
 * Paul Tol's "bright" and "muted" schemes, interleaved so that neighbouring
 * ids differ strongly. Ids beyond the list wrap around.
 */
public final class Palette {
    private static final int[] COLORS = {
        0x4477AA, 0xEE6677, 0x228833, 0xCCBB44, 0x66CCEE, 0xAA3377,
        0x332288, 0x117733, 0x882255, 0x44AA99, 0x999933, 0xDDCC77, 0xCC6677, 0x88CCEE,
    };

    /** Colour of unassigned points. */
    public static final int UNASSIGNED = 0xBBBBBB;

    private Palette() {
    }

    /** RGB of part {@code id} (1-based); {@link #UNASSIGNED} for 0. */
    public static int rgb(int id) {
        return id <= 0 ? UNASSIGNED : COLORS[(id - 1) % COLORS.length];
    }

    public static int size() {
        return COLORS.length;
    }
}
