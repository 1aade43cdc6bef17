package org.rigidparts.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import javax.imageio.ImageIO;
import org.rigidparts.core.Part;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.PreparedPair;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.Segmentation;
import org.rigidparts.feature.FeatureDiagnostics;
import org.rigidparts.feature.FeatureResult;

/**
 * The feature pipeline's debug pictures, like the thesis's figures:
 * correspondences and RANSAC inliers (Fig. 4.9, 4.10), and every part of
 * pose 1 moved by its motion onto pose 2 with the joint-rotation pivots
 * (Fig. 4.12).
 */
public final class DebugPictures {
    private static final int GAP = 16;

    private DebugPictures() {
    }

    /** Both poses side by side; all reciprocal matches in grey, RANSAC inliers in green. */
    public static BufferedImage correspondences(FeatureResult r, int width, int height) {
        BufferedImage img = canvas(2 * width + GAP, height);
        Graphics2D g = graphics(img);
        PreparedPair p = r.prepared();
        for (int pose = 1; pose <= 2; pose++) {
            dots(g, p.object(pose), pose == 1 ? 0 : width + GAP, new Color(0x999999), 2.5);
        }
        FeatureDiagnostics d = r.diagnostics();
        g.setStroke(new BasicStroke(0.8f));
        line(g, p, d.matchSource(), d.matchTarget(), width, new Color(0xBBBBBB));
        g.setStroke(new BasicStroke(1.6f));
        line(g, p, d.inlierSource(), d.inlierTarget(), width, new Color(0x228833));
        g.dispose();
        return img;
    }

    /**
     * Pose 2 in light grey, with every pose-1 part moved by its motion in its
     * colour; each joint rotation's pivot as a cross, with an arc from the
     * parent's angle to the child's: the turn the search found (for the
     * thesis's searches, the arc spans every angle it tried).
     */
    public static BufferedImage alignment(FeatureResult r, int width, int height) {
        BufferedImage img = canvas(width, height);
        Graphics2D g = graphics(img);
        Segmentation s = r.segmentation();
        PartColours colours = PartColours.of(s);
        dots(g, s.points(2), 0, new Color(0xCCCCCC), 4);
        PointSet p1 = s.points(1);
        for (Part part : s.parts()) {
            RigidTransform t = part.transform();
            g.setColor(new Color(colours.rgb(part.id())));
            for (int i = 0; i < p1.size(); i++) {
                if (s.label(1, i) == part.id()) {
                    double x = t.applyX(p1.x(i), p1.y(i)), y = t.applyY(p1.x(i), p1.y(i));
                    g.fill(new Ellipse2D.Double(x - 1.2, y - 1.2, 2.4, 2.4));
                }
            }
        }
        for (FeatureDiagnostics.Rotation rot : r.diagnostics().rotations()) {
            double x = rot.j2x, y = rot.j2y;
            g.setColor(Color.BLACK);
            g.setStroke(new BasicStroke(1.5f));
            g.draw(new Line2D.Double(x - 5, y - 5, x + 5, y + 5));
            g.draw(new Line2D.Double(x - 5, y + 5, x + 5, y - 5));
            double from = rot.parentAngle, to = rot.chosen;
            for (double a : rot.angles) {
                from = Math.min(from, a);
                to = Math.max(to, a);
            }
            if (rot.angles.length <= 1) {
                from = Math.min(rot.parentAngle, rot.chosen);
                to = Math.max(rot.parentAngle, rot.chosen);
            }
            double radius = 22;
            // Java 2D arcs run counter-clockwise on screen, which is y up: negate the angles
            g.setColor(rot.child > 0 ? new Color(0x117733) : new Color(0xCC3311));
            g.setStroke(new BasicStroke(2f));
            g.draw(new java.awt.geom.Arc2D.Double(x - radius, y - radius, 2 * radius, 2 * radius,
                    -Math.toDegrees(to), Math.toDegrees(to - from), java.awt.geom.Arc2D.OPEN));
            g.setStroke(new BasicStroke(1f));
            g.draw(new Line2D.Double(x, y, x + radius * Math.cos(rot.parentAngle), y + radius * Math.sin(rot.parentAngle)));
            double ex = x + radius * Math.cos(rot.chosen), ey = y + radius * Math.sin(rot.chosen);
            g.draw(new Line2D.Double(x, y, ex, ey));
            g.fill(new Ellipse2D.Double(ex - 3, ey - 3, 6, 6));
        }
        g.dispose();
        return img;
    }

    public static void write(FeatureResult r, int width, int height, File correspondences, File alignment)
            throws IOException {
        ImageIO.write(correspondences(r, width, height), "png", correspondences);
        ImageIO.write(alignment(r, width, height), "png", alignment);
    }

    private static void line(Graphics2D g, PreparedPair p, int[] a, int[] b, int width, Color c) {
        g.setColor(c);
        for (int k = 0; k < a.length; k++) {
            double x1 = p.object(1).x(a[k]), y1 = p.object(1).y(a[k]);
            double x2 = p.object(2).x(b[k]) + width + GAP, y2 = p.object(2).y(b[k]);
            g.draw(new Line2D.Double(x1 + 0.5, y1 + 0.5, x2 + 0.5, y2 + 0.5));
        }
    }

    private static void dots(Graphics2D g, PointSet p, int ox, Color c, double size) {
        g.setColor(c);
        for (int i = 0; i < p.size(); i++) {
            g.fill(new Ellipse2D.Double(ox + p.x(i) + 0.5 - size / 2, p.y(i) + 0.5 - size / 2, size, size));
        }
    }

    private static BufferedImage canvas(int w, int h) {
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, w, h);
        g.dispose();
        return img;
    }

    private static Graphics2D graphics(BufferedImage img) {
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        return g;
    }
}
