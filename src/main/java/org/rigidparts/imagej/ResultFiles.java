package org.rigidparts.imagej;

import java.io.File;
import java.io.IOException;
import org.rigidparts.core.Segmentation;
import org.rigidparts.io.CsvTables;
import org.rigidparts.render.OverlayPicture;

/**
 * The files a segmentation is saved as, the same from the CLI's
 * {@code segment} and from the plugin's {@code save_to} option:
 * {@code <stem>-labels.tif}, {@code <stem>-parts.csv},
 * {@code <stem>-joints.csv}, and the figure as {@code <stem>-overlay.png}
 * and {@code <stem>-overlay.svg}.
 */
public final class ResultFiles {
    /** What each file's name adds to the stem, in the order they are written. */
    public static final java.util.List<String> SUFFIXES = java.util.Collections.unmodifiableList(
            java.util.Arrays.asList("-labels.tif", "-parts.csv", "-joints.csv", "-overlay.png", "-overlay.svg"));

    private ResultFiles() {
    }

    /** Writes the five files of {@code s} into {@code dir}, which must exist. */
    public static void write(Segmentation s, String stem, int width, int height, File dir) throws IOException {
        StackFiles.save(StackFiles.labelStack(stem + "-labels", width, height, s),
                new File(dir, stem + "-labels.tif"));
        CsvTables.writeParts(new File(dir, stem + "-parts.csv"), s);
        CsvTables.writeJoints(new File(dir, stem + "-joints.csv"), s.joints());
        OverlayPicture.write(s, width, height, new File(dir, stem + "-overlay.png"));
        OverlayPicture.writeSvg(s, width, height, new File(dir, stem + "-overlay.svg"));
    }
}
