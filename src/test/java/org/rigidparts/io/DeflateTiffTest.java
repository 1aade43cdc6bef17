package org.rigidparts.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.ImagePlus;
import ij.io.Opener;
import java.io.File;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class DeflateTiffTest {
    @TempDir
    Path tmp;

    @Test
    void imageJReadsBackTheSameStack() throws Exception {
        Random r = new Random(1);
        for (int bits : new int[] {8, 16}) {
            int w = 37, h = 23;
            int[] a = new int[w * h], b = new int[w * h];
            for (int i = 0; i < a.length; i++) {
                a[i] = r.nextInt(bits == 8 ? 256 : 65536);
                b[i] = i % 5 == 0 ? 0 : 255;
            }
            File f = tmp.resolve("s" + bits + ".tif").toFile();
            DeflateTiff.write(f, w, h, bits, Arrays.asList(a, b));
            ImagePlus imp = new Opener().openImage(f.getPath());
            assertEquals(2, imp.getStackSize());
            assertEquals(bits, imp.getBitDepth());
            for (int i = 0; i < a.length; i++) {
                assertEquals(a[i], imp.getStack().getProcessor(1).get(i));
                assertEquals(b[i], imp.getStack().getProcessor(2).get(i));
            }
        }
    }

    @Test
    void mostlyWhiteImagesShrink() throws Exception {
        int[] white = new int[400 * 400];
        Arrays.fill(white, 255);
        File f = tmp.resolve("white.tif").toFile();
        DeflateTiff.write(f, 400, 400, 8, Arrays.asList(white, white));
        assertTrue(f.length() < 4000, f.length() + " bytes");
    }
}
