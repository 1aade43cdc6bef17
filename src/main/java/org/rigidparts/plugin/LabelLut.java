package org.rigidparts.plugin;

import ij.process.LUT;
import org.rigidparts.render.Palette;

/**
 * A categorical LUT for label stacks in the spirit of Glasbey's: 0 black,
 * every label in its part colour of the overlay, so that stack and overlay
 * agree. Labels repeat the palette beyond its length.
 */
public final class LabelLut {
    private LabelLut() {
    }

    public static LUT create() {
        byte[] r = new byte[256], g = new byte[256], b = new byte[256];
        for (int i = 1; i < 256; i++) {
            int c = Palette.rgb(i);
            r[i] = (byte) (c >> 16);
            g[i] = (byte) (c >> 8);
            b[i] = (byte) c;
        }
        return new LUT(r, g, b);
    }
}
