package org.rigidparts.plugin;

import ij.gui.OvalRoi;
import ij.gui.Overlay;
import ij.gui.Roi;
import ij.gui.ShapeRoi;
import ij.gui.TextRoi;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.geom.Ellipse2D;
import java.awt.geom.GeneralPath;
import java.awt.geom.Rectangle2D;
import org.rigidparts.core.Joint;
import org.rigidparts.core.Part;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;
import org.rigidparts.render.FigureScale;
import org.rigidparts.render.PartColours;

/**
 * A segmentation as an ImageJ overlay, without touching the pixels: per
 * part and slice a selection of its points filled in the part's colour (the
 * same in both slices), so that Overlay > To ROI Manager gives selections
 * one can measure; the part's number at its centre; every joint as a ring
 * with its number. A part whose motion explains less than
 * Segmentation.RELIABLE_SHARE of its points gets a dashed box, and an
 * unreliable result says so above the object. Each ROI is bound to its slice with setPosition. Sizes
 * grow with the object (FigureScale), so a large image zoomed out still
 * shows them.
 */
public final class PartOverlay {
    /** Hull spacing, px, up to which every pixel of the hull is a point (a dense hull). */
    static final double DENSE_SPACING = 1.5;

    private PartOverlay() {
    }

    public static Overlay of(Segmentation s) {
        Overlay overlay = new Overlay();
        PartColours colours = PartColours.of(s);
        FigureScale scale = FigureScale.of(s);
        Font font = new Font(Font.SANS_SERIF, Font.BOLD, scale.fontSize());
        for (int pose = 1; pose <= 2; pose++) {
            for (Part part : s.parts()) {
                Color colour = new Color(colours.rgb(part.id()));
                Roi roi = partRoi(s, pose, part.id(), scale, colour);
                if (roi == null) {
                    continue;
                }
                roi.setName(String.format("%s part %d, slice %d", s.method(), part.id(), pose));
                roi.setPosition(pose);
                overlay.add(roi);
                if (s.confidence().part(part.id()) < Segmentation.RELIABLE_SHARE) {
                    overlay.add(doubtful(roi.getBounds(), scale, colour, String.format(
                            "%s part %d explained %.0f%%, slice %d", s.method(), part.id(),
                            100 * s.confidence().part(part.id()), pose), pose));
                }
                double[] at = scale.labelPosition(s, pose, part.id());
                overlay.add(text(String.valueOf(part.id()), at[0], at[1], font, colour,
                        String.format("%s part %d number, slice %d", s.method(), part.id(), pose), pose));
            }
            if (!s.reliable()) {
                double[] box = FigureScale.bounds(s);
                overlay.add(text(Segmentation.UNRELIABLE_NOTE, box[0] + 0.5 * (box[2] - box[0]),
                        Math.max(scale.fontSize(), box[1] - scale.fontSize()), font, new Color(PartColours.WARNING),
                        String.format("%s unreliable, slice %d", s.method(), pose), pose));
            }
            double ring = scale.ringRadius();
            for (Joint j : s.joints()) {
                Roi c = new OvalRoi(j.x(pose) + 0.5 - ring, j.y(pose) + 0.5 - ring, 2 * ring, 2 * ring);
                c.setStrokeColor(Color.BLACK);
                c.setStrokeWidth(scale.strokeWidth());
                c.setName(String.format("%s joint %d (parts %d-%d), slice %d", s.method(), j.id(), j.partA(),
                        j.partB(), pose));
                c.setPosition(pose);
                overlay.add(c);
                overlay.add(text("J" + j.id(), j.x(pose) + 1.2 * ring, j.y(pose) - 1.2 * ring, font.deriveFont(
                        Font.PLAIN, 0.8f * scale.fontSize()), Color.BLACK,
                        String.format("%s joint %d number, slice %d", s.method(), j.id(), pose), pose));
            }
        }
        return overlay;
    }

    /** A dashed box around a part whose motion explains too few of its points. */
    private static Roi doubtful(java.awt.Rectangle r, FigureScale scale, Color colour, String name, int pose) {
        double pad = 2 * scale.strokeWidth();
        Roi box = new Roi(r.x - pad, r.y - pad, r.width + 2 * pad, r.height + 2 * pad);
        float w = scale.strokeWidth(), dash = 4 * w;
        box.setStroke(new BasicStroke(w, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10, new float[] {dash, dash},
                0));
        box.setStrokeColor(colour);
        box.setName(name);
        box.setPosition(pose);
        return box;
    }

    /** A label centred on (x, y). */
    private static Roi text(String label, double x, double y, Font font, Color colour, String name, int pose) {
        TextRoi t = new TextRoi(0, 0, label, font);
        t.setAntiAlias(true);
        java.awt.Rectangle r = t.getBounds();
        t.setLocation(x - r.width / 2.0, y - r.height / 2.0);
        t.setStrokeColor(colour);
        t.setName(name);
        t.setPosition(pose);
        return t;
    }

    /**
     * The points of one part in one slice as one composite selection: a
     * pixel square per point of a dense hull, so that the selection is
     * exactly the part's pixels, and a dot as wide as FigureScale's on a
     * sparser one; filled in the part's colour, with none of the black
     * borders of ImageJ's point markers, which drown a dense hull's colours.
     * Null when the part has no point there.
     */
    private static Roi partRoi(Segmentation s, int pose, int id, FigureScale scale, Color colour) {
        PointSet p = s.points(pose);
        double d = s.resolution() <= DENSE_SPACING ? 1 : scale.dotDiameter();
        GeneralPath path = new GeneralPath();
        boolean any = false;
        for (int i = 0; i < p.size(); i++) {
            if (s.label(pose, i) != id) {
                continue;
            }
            double x = Math.round(p.x(i)) + 0.5 - d / 2, y = Math.round(p.y(i)) + 0.5 - d / 2;
            path.append(d <= 1 ? new Rectangle2D.Double(x, y, d, d) : new Ellipse2D.Double(x, y, d, d), false);
            any = true;
        }
        if (!any) {
            return null;
        }
        ShapeRoi roi = new ShapeRoi(path);
        roi.setFillColor(colour);
        return roi;
    }
}
