package org.rigidparts.core;

import java.util.Locale;

/**
 * How an image became the points of a pose pair: which shade was the
 * object, and per slice how many object pixels there were, how many lay in
 * filled regions, and how many hull points were kept.
 */
public final class InputReading {
    /** Points handed over as points, not read from an image. */
    public static final InputReading POINTS = new InputReading(false, false, new int[0], new int[0], new int[0]);

    private final boolean lightOnDark;
    private final boolean invertedLut;
    private final int[] objectPixels;
    private final int[] filledPixels;
    private final int[] hullPoints;

    /**
     * @param lightOnDark whether the object was the light shade (the image border was mostly dark)
     * @param invertedLut whether the image shows its values through an inverting lookup table
     */
    public InputReading(boolean lightOnDark, boolean invertedLut, int[] objectPixels, int[] filledPixels,
            int[] hullPoints) {
        if (objectPixels.length != filledPixels.length || objectPixels.length != hullPoints.length) {
            throw new IllegalArgumentException("one count of each kind per slice is needed");
        }
        this.lightOnDark = lightOnDark;
        this.invertedLut = invertedLut;
        this.objectPixels = objectPixels.clone();
        this.filledPixels = filledPixels.clone();
        this.hullPoints = hullPoints.clone();
    }

    /** Whether the points were read from an image. */
    public boolean fromImage() {
        return objectPixels.length > 0;
    }

    public boolean lightOnDark() {
        return lightOnDark;
    }

    /** Whether some slice held a filled region, whose boundary was taken as its hull. */
    public boolean filled() {
        for (int f : filledPixels) {
            if (f > 0) {
                return true;
            }
        }
        return false;
    }

    /** "dark_on_light" or "light_on_dark", as the parts table says it; "points" for points given as such. */
    public String polarityLabel() {
        return !fromImage() ? "points" : lightOnDark ? "light_on_dark" : "dark_on_light";
    }

    /** "filled" when a filled region's boundary was taken, else "lines"; "points" for points given as such. */
    public String hullLabel() {
        return !fromImage() ? "points" : filled() ? "filled" : "lines";
    }

    /**
     * ", filled", ", light on dark" or ", filled, light on dark" for
     * one-line summaries; empty for lines dark on light, the usual input.
     */
    public String note() {
        return (filled() ? ", filled" : "") + (lightOnDark ? ", light on dark" : "");
    }

    /**
     * One sentence for the Log, e.g. "Input: dark object on a light
     * background; slice 1: filled, 15,210 object pixels, 1,402 boundary
     * points; slice 2: ...".
     */
    public String describe() {
        if (!fromImage()) {
            return "Input: points.";
        }
        StringBuilder b = new StringBuilder("Input: ");
        b.append(lightOnDark ? "light object on a dark background" : "dark object on a light background");
        if (invertedLut) {
            b.append(" (as shown through the inverting LUT)");
        }
        for (int s = 0; s < objectPixels.length; s++) {
            b.append(String.format(Locale.ROOT, "; slice %d: ", s + 1));
            if (filledPixels[s] == 0) {
                b.append(String.format(Locale.ROOT, "lines, %,d points", hullPoints[s]));
            } else {
                b.append(String.format(Locale.ROOT, "filled, %,d object pixels, %,d hull points", objectPixels[s],
                        hullPoints[s]));
            }
        }
        return b.append('.').toString();
    }
}
