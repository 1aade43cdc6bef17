package org.rigidparts.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import javax.imageio.ImageIO;
import org.rigidparts.core.Joint;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;

/**
 * The overlay picture of the CLI: both poses side by side on white, every
 * point in its part's colour (the same in both poses), joints as rings.
 * Plain Java 2D, so it works headless and without ImageJ.
 */
public final class OverlayPicture {
    private static final int GAP = 16;

    private OverlayPicture() {
    }

    public static BufferedImage draw(Segmentation s, int width, int height) {
        BufferedImage img = new BufferedImage(2 * width + GAP, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, img.getWidth(), img.getHeight());
        g.setColor(new Color(0xDDDDDD));
        g.fillRect(width, 0, GAP, height);
        // Dense hulls are drawn pixel by pixel; sparse tracings get dots that can be seen.
        double dot = Math.max(1.0, Math.min(6.0, 0.6 * s.resolution()));
        double ring = Math.max(6.0, 1.5 * s.resolution());
        for (int pose = 1; pose <= 2; pose++) {
            int ox = pose == 1 ? 0 : width + GAP;
            PointSet p = s.points(pose);
            for (int i = 0; i < p.size(); i++) {
                g.setColor(new Color(Palette.rgb(s.label(pose, i))));
                double x = ox + p.x(i) + 0.5, y = p.y(i) + 0.5;
                if (dot <= 1.0) {
                    g.fillRect(ox + (int) p.x(i), (int) p.y(i), 1, 1);
                } else {
                    g.fill(new Ellipse2D.Double(x - dot / 2, y - dot / 2, dot, dot));
                }
            }
            for (Joint j : s.joints()) {
                double x = ox + j.x(pose) + 0.5, y = j.y(pose) + 0.5;
                Ellipse2D.Double c = new Ellipse2D.Double(x - ring, y - ring, 2 * ring, 2 * ring);
                g.setStroke(new BasicStroke(3.5f));
                g.setColor(Color.BLACK);
                g.draw(c);
                g.setStroke(new BasicStroke(1.5f));
                g.setColor(Color.WHITE);
                g.draw(c);
            }
        }
        g.dispose();
        return img;
    }

    public static void write(Segmentation s, int width, int height, File file) throws IOException {
        if (!ImageIO.write(draw(s, width, height), "png", file)) {
            throw new IOException("no PNG writer available");
        }
    }
}
