package org.rigidparts.render;

import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.Locale;
import javax.imageio.ImageIO;
import org.rigidparts.core.Joint;
import org.rigidparts.core.Part;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;

/**
 * The figure of a result ({@code -overlay.png} and {@code -overlay.svg}):
 * both poses side by side on white, cropped to the object with a margin and
 * enlarged when it is small, every point in its part's colour (PartColours,
 * the same in both poses), part numbers, joints as rings with their numbers,
 * and a legend of part, colour, rotation and the share of its points its
 * motion explains. A part that explains too few gets a dashed box, and an
 * unreliable result says so at the top. One drawing for both formats, in
 * plain Java, so it works headless and without ImageJ.
 */
public final class OverlayPicture {
    /** A figure's poses are enlarged by whole factors until the object spans about this many pixels. */
    static final int TARGET_EXTENT = 500;
    static final int MAX_ENLARGEMENT = 4;
    private static final int SEPARATOR = 0xDDDDDD;

    private final Segmentation s;
    private final FigureScale scale;
    private final PartColours colours;
    /** The crop, image px: its corner and size. */
    private final int x0;
    private final int y0;
    private final int cropW;
    private final int cropH;
    /** The whole-number enlargement of the crop. */
    private final int k;
    /** Sizes of a 1:1 view of a small object times this. */
    private final double unit;
    private final int gap;
    private final int fontSize;
    private final Legend legend;

    private OverlayPicture(Segmentation s, int width, int height) {
        this.s = s;
        scale = FigureScale.of(s);
        colours = PartColours.of(s);
        double[] box = FigureScale.bounds(s);
        double margin = Math.max(16, 0.05 * Math.max(box[2] - box[0], box[3] - box[1])) + scale.ringRadius();
        x0 = (int) Math.max(0, Math.floor(box[0] - margin));
        y0 = (int) Math.max(0, Math.floor(box[1] - margin));
        cropW = Math.max(1, (int) Math.min(width, Math.ceil(box[2] + 1 + margin)) - x0);
        cropH = Math.max(1, (int) Math.min(height, Math.ceil(box[3] + 1 + margin)) - y0);
        k = (int) Math.max(1, Math.min(MAX_ENLARGEMENT, TARGET_EXTENT / Math.max(cropW, cropH)));
        unit = scale.unit() * k;
        gap = (int) Math.round(12 * unit);
        fontSize = (int) Math.round(12 * unit);
        legend = new Legend(s.parts().size(), fontSize, width());
    }

    private int width() {
        return 2 * cropW * k + gap;
    }

    private int height() {
        return cropH * k + legend.height;
    }

    public static BufferedImage draw(Segmentation s, int width, int height) {
        OverlayPicture f = new OverlayPicture(s, width, height);
        Java2dCanvas c = new Java2dCanvas(f.width(), f.height());
        f.paint(c);
        return c.finish();
    }

    /** The same figure as an SVG document. */
    public static String svg(Segmentation s, int width, int height) {
        OverlayPicture f = new OverlayPicture(s, width, height);
        SvgCanvas c = new SvgCanvas(f.width(), f.height());
        f.paint(c);
        return c.finish();
    }

    private void paint(FigureCanvas c) {
        c.fillRect(cropW * k, 0, gap, cropH * k, SEPARATOR);
        // a dense hull is drawn pixel by pixel, enlarged with the figure and at least 2 px wide so that
        // its colours read in print; a tracing's points as dots
        boolean pixels = s.resolution() <= 1.5;
        double dot = pixels ? Math.max(2, k) : scale.dotDiameter() * k;
        for (int pose = 1; pose <= 2; pose++) {
            double ox = (pose == 1 ? 0 : cropW * k + gap) - x0 * k, oy = -y0 * k;
            PointSet p = s.points(pose);
            for (int i = 0; i < p.size(); i++) {
                int rgb = colours.rgb(s.label(pose, i));
                double cx = ox + (p.x(i) + 0.5) * k, cy = oy + (p.y(i) + 0.5) * k;
                if (pixels) {
                    c.fillRect(cx - dot / 2, cy - dot / 2, dot, dot, rgb);
                } else {
                    c.fillCircle(cx, cy, dot, rgb);
                }
            }
            for (Part part : s.parts()) {
                int rgb = colours.rgb(part.id());
                if (s.confidence().part(part.id()) < Segmentation.RELIABLE_SHARE) {
                    doubtful(c, pose, part.id(), ox, oy, rgb);
                }
                double[] at = scale.labelPosition(s, pose, part.id());
                if (!Double.isNaN(at[0])) {
                    c.text(String.valueOf(part.id()), ox + at[0] * k, oy + at[1] * k, fontSize, true, rgb, true);
                }
            }
            double ring = scale.ringRadius() * k;
            for (Joint j : s.joints()) {
                double x = ox + (j.x(pose) + 0.5) * k, y = oy + (j.y(pose) + 0.5) * k;
                c.ring(x, y, ring, 2.5 * unit, unit);
                c.text("J" + j.id(), x + 1.3 * ring, y - 1.3 * ring, 0.8 * fontSize, false, 0x000000, true);
            }
        }
        if (!s.reliable()) {
            c.text(Segmentation.UNRELIABLE_NOTE, width() / 2.0, fontSize, fontSize, true, PartColours.WARNING, true);
        }
        legend.draw(c, cropH * k);
    }

    /** A dashed box around a part whose motion explains too few of its points. */
    private void doubtful(FigureCanvas c, int pose, int id, double ox, double oy, int rgb) {
        double[] b = FigureScale.bounds(s, pose, id);
        if (b == null) {
            return;
        }
        double pad = 3 * unit;
        c.dashedRect(ox + b[0] * k - pad, oy + b[1] * k - pad, (b[2] - b[0] + 1) * k + 2 * pad,
                (b[3] - b[1] + 1) * k + 2 * pad, 1.5 * unit, rgb);
    }

    /** Rows of "swatch, part number, rotation, explained share" under the poses. */
    private final class Legend {
        final int size;
        final int cellWidth;
        final int rowHeight;
        final int columns;
        final int height;

        Legend(int parts, int size, int width) {
            this.size = size;
            cellWidth = 11 * size;
            rowHeight = (int) Math.round(1.6 * size);
            columns = Math.max(1, width / cellWidth);
            int rows = (parts + columns - 1) / columns;
            height = rows == 0 ? 0 : rows * rowHeight + size;
        }

        void draw(FigureCanvas c, int top) {
            int n = 0;
            for (Part p : s.parts()) {
                int x = (n % columns) * cellWidth + size / 2, y = top + size / 2 + (n / columns) * rowHeight;
                c.fillRect(x, y + size / 4, size, size, colours.rgb(p.id()));
                // rounded first, so that a small negative angle does not print as -0.0
                double degrees = Math.round(10 * p.transform().angleDegrees()) / 10.0 + 0.0;
                c.text(String.format(Locale.ROOT, "%d: %.1f\u00b0, %.0f%%", p.id(), degrees,
                        100 * s.confidence().part(p.id())), x + (int) (1.4 * size), y + size, size, false, 0x000000,
                        false);
                n++;
            }
        }
    }

    public static void write(Segmentation s, int width, int height, File file) throws IOException {
        if (!ImageIO.write(draw(s, width, height), "png", file)) {
            throw new IOException("no PNG writer available");
        }
    }

    public static void writeSvg(Segmentation s, int width, int height, File file) throws IOException {
        try (Writer w = new OutputStreamWriter(Files.newOutputStream(file.toPath()), StandardCharsets.UTF_8)) {
            w.write(svg(s, width, height));
        }
    }
}
