package org.rigidparts.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.util.Locale;
import javax.imageio.ImageIO;
import org.rigidparts.core.Joint;
import org.rigidparts.core.Part;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;

/**
 * The figure of a result ({@code -overlay.png}): both poses side by side on
 * white, cropped to the object with a margin and enlarged when it is small,
 * every point in its part's colour (PartColours, the same in both poses),
 * part numbers, joints as rings with their numbers, and a legend of part,
 * colour, rotation and the share of its points its motion explains. A part
 * that explains too few gets a dashed box, and an unreliable result says so
 * at the top. Plain Java 2D, so it works headless and without
 * ImageJ.
 */
public final class OverlayPicture {
    /** A figure's poses are enlarged by whole factors until the object spans about this many pixels. */
    static final int TARGET_EXTENT = 500;
    static final int MAX_ENLARGEMENT = 4;

    private OverlayPicture() {
    }

    public static BufferedImage draw(Segmentation s, int width, int height) {
        FigureScale scale = FigureScale.of(s);
        PartColours colours = PartColours.of(s);
        double[] box = FigureScale.bounds(s);
        double margin = Math.max(16, 0.05 * Math.max(box[2] - box[0], box[3] - box[1])) + scale.ringRadius();
        int x0 = (int) Math.max(0, Math.floor(box[0] - margin)), y0 = (int) Math.max(0, Math.floor(box[1] - margin));
        int x1 = (int) Math.min(width, Math.ceil(box[2] + 1 + margin));
        int y1 = (int) Math.min(height, Math.ceil(box[3] + 1 + margin));
        int cropW = Math.max(1, x1 - x0), cropH = Math.max(1, y1 - y0);
        int k = (int) Math.max(1, Math.min(MAX_ENLARGEMENT, TARGET_EXTENT / Math.max(cropW, cropH)));
        double unit = scale.unit() * k;
        int gap = (int) Math.round(12 * unit);
        Font font = new Font(Font.SANS_SERIF, Font.BOLD, (int) Math.round(12 * unit));
        Legend legend = new Legend(s, colours, font, 2 * cropW * k + gap);
        BufferedImage img = new BufferedImage(2 * cropW * k + gap, cropH * k + legend.height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, img.getWidth(), img.getHeight());
        g.setColor(new Color(0xDDDDDD));
        g.fillRect(cropW * k, 0, gap, cropH * k);
        // a dense hull is drawn pixel by pixel, enlarged with the figure and at least 2 px wide so that
        // its colours read in print; a tracing's points as dots
        double dot = s.resolution() <= 1.5 ? Math.max(2, k) : scale.dotDiameter() * k;
        for (int pose = 1; pose <= 2; pose++) {
            double ox = (pose == 1 ? 0 : cropW * k + gap) - x0 * k, oy = -y0 * k;
            PointSet p = s.points(pose);
            for (int i = 0; i < p.size(); i++) {
                g.setColor(new Color(colours.rgb(s.label(pose, i))));
                double cx = ox + (p.x(i) + 0.5) * k, cy = oy + (p.y(i) + 0.5) * k;
                g.fill(s.resolution() <= 1.5 ? new Rectangle2D.Double(cx - dot / 2, cy - dot / 2, dot, dot)
                        : new Ellipse2D.Double(cx - dot / 2, cy - dot / 2, dot, dot));
            }
            g.setFont(font);
            for (Part part : s.parts()) {
                if (s.confidence().part(part.id()) < Segmentation.RELIABLE_SHARE) {
                    doubtful(g, s, pose, part.id(), ox, oy, k, unit, new Color(colours.rgb(part.id())));
                }
                double[] at = scale.labelPosition(s, pose, part.id());
                if (!Double.isNaN(at[0])) {
                    centred(g, String.valueOf(part.id()), ox + at[0] * k, oy + at[1] * k,
                            new Color(colours.rgb(part.id())));
                }
            }
            double ring = scale.ringRadius() * k;
            g.setFont(font.deriveFont(Font.PLAIN, 0.8f * font.getSize()));
            for (Joint j : s.joints()) {
                double x = ox + (j.x(pose) + 0.5) * k, y = oy + (j.y(pose) + 0.5) * k;
                Ellipse2D.Double c = new Ellipse2D.Double(x - ring, y - ring, 2 * ring, 2 * ring);
                g.setStroke(new BasicStroke((float) (2.5 * unit)));
                g.setColor(Color.BLACK);
                g.draw(c);
                g.setStroke(new BasicStroke((float) unit));
                g.setColor(Color.WHITE);
                g.draw(c);
                centred(g, "J" + j.id(), x + 1.3 * ring, y - 1.3 * ring, Color.BLACK);
            }
        }
        if (!s.reliable()) {
            g.setFont(font);
            centred(g, "unreliable, check the result", img.getWidth() / 2.0, font.getSize(), new Color(0xCC0000));
        }
        legend.draw(g, cropH * k);
        g.dispose();
        return img;
    }

    /** A dashed box around a part whose motion explains too few of its points. */
    private static void doubtful(Graphics2D g, Segmentation s, int pose, int id, double ox, double oy, int k,
            double unit, Color colour) {
        double[] b = FigureScale.bounds(s, pose, id);
        if (b == null) {
            return;
        }
        double pad = 3 * unit;
        float w = (float) (1.5 * unit);
        g.setStroke(new BasicStroke(w, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10, new float[] {4 * w, 4 * w},
                0));
        g.setColor(colour);
        g.draw(new Rectangle2D.Double(ox + b[0] * k - pad, oy + b[1] * k - pad, (b[2] - b[0] + 1) * k + 2 * pad,
                (b[3] - b[1] + 1) * k + 2 * pad));
    }

    /** Text centred on (x, y), with a thin white halo so that it reads over hull lines. */
    private static void centred(Graphics2D g, String text, double x, double y, Color colour) {
        FontMetrics m = g.getFontMetrics();
        float tx = (float) (x - m.stringWidth(text) / 2.0), ty = (float) (y + (m.getAscent() - m.getDescent()) / 2.0);
        g.setColor(Color.WHITE);
        for (int d = 0; d < 4; d++) {
            g.drawString(text, tx + (d < 2 ? -1 : 1), ty + (d % 2 == 0 ? -1 : 1));
        }
        g.setColor(colour);
        g.drawString(text, tx, ty);
    }

    /** Rows of "swatch, part number, rotation" under the poses. */
    private static final class Legend {
        final Segmentation s;
        final PartColours colours;
        final Font font;
        final int cellWidth;
        final int rowHeight;
        final int columns;
        final int height;

        Legend(Segmentation s, PartColours colours, Font font, int width) {
            this.s = s;
            this.colours = colours;
            this.font = font.deriveFont(Font.PLAIN);
            int size = this.font.getSize();
            cellWidth = 11 * size;
            rowHeight = (int) Math.round(1.6 * size);
            columns = Math.max(1, width / cellWidth);
            int rows = (s.parts().size() + columns - 1) / columns;
            height = rows == 0 ? 0 : rows * rowHeight + size;
        }

        void draw(Graphics2D g, int top) {
            g.setFont(font);
            int size = font.getSize(), n = 0;
            for (Part p : s.parts()) {
                int x = (n % columns) * cellWidth + size / 2, y = top + size / 2 + (n / columns) * rowHeight;
                g.setColor(new Color(colours.rgb(p.id())));
                g.fillRect(x, y + size / 4, size, size);
                g.setColor(Color.BLACK);
                // rounded first, so that a small negative angle does not print as -0.0
                double degrees = Math.round(10 * p.transform().angleDegrees()) / 10.0 + 0.0;
                g.drawString(String.format(Locale.ROOT, "%d: %.1f\u00b0, %.0f%%", p.id(), degrees,
                        100 * s.confidence().part(p.id())),
                        x + (int) (1.4 * size), y + size);
                n++;
            }
        }
    }

    public static void write(Segmentation s, int width, int height, File file) throws IOException {
        if (!ImageIO.write(draw(s, width, height), "png", file)) {
            throw new IOException("no PNG writer available");
        }
    }
}
