package org.rigidparts.render;

/**
 * Categorical part colours, built the way Glasbey et al. (2007) build
 * theirs: from a grid of sRGB colours with a lightness of 25-75 (visible as
 * thin lines on white and apart from black hull pixels) and a chroma of at
 * least 20 (no greys, which read as unassigned), each next colour
 * is the one farthest, by CIEDE2000, from white, black, the grey of
 * unassigned points and every colour taken so far. So any two early colours
 * are far apart, and later ones as far as the gamut allows. Ids beyond the
 * list wrap around; {@link PartColours} gives touching parts far-apart ones.
 */
public final class Palette {
    /** Colour of unassigned points. */
    public static final int UNASSIGNED = 0xBBBBBB;
    /** How many colours there are: more than any result in the benchmarks has parts. */
    public static final int SIZE = 32;
    /** Levels per channel of the candidate grid, 0 to 255 in steps of 17. */
    private static final int LEVELS = 16;
    private static final double MIN_LIGHTNESS = 25;
    private static final double MAX_LIGHTNESS = 75;
    private static final double MIN_CHROMA = 20;
    private static final int[] COLORS = build();

    private Palette() {
    }

    private static int[] build() {
        int[] candidates = new int[LEVELS * LEVELS * LEVELS];
        double[][] labs = new double[candidates.length][];
        int n = 0;
        for (int r = 0; r < LEVELS; r++) {
            for (int g = 0; g < LEVELS; g++) {
                for (int b = 0; b < LEVELS; b++) {
                    int rgb = (17 * r) << 16 | (17 * g) << 8 | 17 * b;
                    double[] lab = Cielab.lab(rgb);
                    if (lab[0] >= MIN_LIGHTNESS && lab[0] <= MAX_LIGHTNESS
                            && Math.hypot(lab[1], lab[2]) >= MIN_CHROMA) {
                        candidates[n] = rgb;
                        labs[n++] = lab;
                    }
                }
            }
        }
        double[] nearest = new double[n];
        java.util.Arrays.fill(nearest, Double.POSITIVE_INFINITY);
        for (int reference : new int[] {0xFFFFFF, 0x000000, UNASSIGNED}) {
            farther(nearest, labs, n, Cielab.lab(reference));
        }
        int[] out = new int[SIZE];
        for (int k = 0; k < SIZE; k++) {
            int best = 0;
            for (int c = 1; c < n; c++) {
                if (nearest[c] > nearest[best]) {
                    best = c;
                }
            }
            out[k] = candidates[best];
            farther(nearest, labs, n, labs[best]);
        }
        return out;
    }

    /** Lowers each candidate's distance to the nearest colour taken, now that {@code taken} is. */
    private static void farther(double[] nearest, double[][] labs, int n, double[] taken) {
        for (int c = 0; c < n; c++) {
            nearest[c] = Math.min(nearest[c], Cielab.deltaE2000(labs[c], taken));
        }
    }

    /** RGB of part {@code id} (1-based) in palette order; {@link #UNASSIGNED} for 0. */
    public static int rgb(int id) {
        return id <= 0 ? UNASSIGNED : COLORS[(id - 1) % SIZE];
    }
}
