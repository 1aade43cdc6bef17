package org.rigidparts.plugin;

import ij.process.LUT;
import org.rigidparts.render.PartColours;

/**
 * A categorical LUT for a result's label stack: 0 black, every label in its
 * part's colour of the overlay (PartColours), so that stack and overlay
 * agree.
 */
public final class LabelLut {
    private LabelLut() {
    }

    public static LUT create(PartColours colours) {
        byte[] r = new byte[256], g = new byte[256], b = new byte[256];
        for (int i = 1; i < 256; i++) {
            int c = colours.rgb(i);
            r[i] = (byte) (c >> 16);
            g[i] = (byte) (c >> 8);
            b[i] = (byte) c;
        }
        return new LUT(r, g, b);
    }
}
