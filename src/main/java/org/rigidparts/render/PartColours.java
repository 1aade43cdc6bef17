package org.rigidparts.render;

import java.util.List;
import org.rigidparts.core.Joint;
import org.rigidparts.core.Part;
import org.rigidparts.core.Segmentation;

/**
 * The colour of each part of one result, the same in both poses and in
 * every picture, table LUT and overlay of it. Parts take palette colours in
 * id order, each the unused one farthest (CIEDE2000) from the colours of the
 * parts it shares a joint with, so that touching parts never look alike.
 */
public final class PartColours {
    /** The colour of the "unreliable" note on overlays and figures, apart from every part colour. */
    public static final int WARNING = 0xCC0000;

    private final int[] rgb;

    private PartColours(int[] rgb) {
        this.rgb = rgb;
    }

    public static PartColours of(Segmentation s) {
        int max = 0;
        for (Part p : s.parts()) {
            max = Math.max(max, p.id());
        }
        return of(max, s.joints());
    }

    /** Colours for parts 1..{@code parts} linked by {@code joints}. */
    static PartColours of(int parts, List<Joint> joints) {
        int[] rgb = new int[parts + 1];
        rgb[0] = Palette.UNASSIGNED;
        boolean[] used = new boolean[Palette.SIZE];
        int usedCount = 0;
        for (int id = 1; id <= parts; id++) {
            if (usedCount == Palette.SIZE) {
                java.util.Arrays.fill(used, false);
                usedCount = 0;
            }
            int best = -1;
            double bestDistance = -1;
            for (int k = 0; k < Palette.SIZE; k++) {
                if (used[k]) {
                    continue;
                }
                double d = Double.POSITIVE_INFINITY;
                for (Joint j : joints) {
                    int other = j.partA() == id ? j.partB() : j.partB() == id ? j.partA() : 0;
                    if (other > 0 && other < id) {
                        d = Math.min(d, Cielab.distance(Palette.rgb(k + 1), rgb[other]));
                    }
                }
                if (d > bestDistance) {
                    best = k;
                    bestDistance = d;
                }
            }
            used[best] = true;
            usedCount++;
            rgb[id] = Palette.rgb(best + 1);
        }
        return new PartColours(rgb);
    }

    /** RGB of part {@code id}; the unassigned grey for 0 and for ids the result does not have. */
    public int rgb(int id) {
        return id > 0 && id < rgb.length ? rgb[id] : Palette.UNASSIGNED;
    }
}
