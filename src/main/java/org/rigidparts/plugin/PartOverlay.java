package org.rigidparts.plugin;

import ij.gui.OvalRoi;
import ij.gui.Overlay;
import ij.gui.ImageRoi;
import ij.gui.Roi;
import java.awt.Color;
import org.rigidparts.core.Joint;
import org.rigidparts.core.Part;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;
import org.rigidparts.render.Palette;

/**
 * A segmentation as an ImageJ overlay, without touching the pixels: for every
 * part and slice one image ROI that paints its points in the part's colour
 * (the same colour in both slices), and every joint as a circle in both
 * slices. Each ROI is bound to
 * its slice with setPosition, so scrolling shows each pose's own overlay.
 */
public final class PartOverlay {
    private PartOverlay() {
    }

    public static Overlay of(Segmentation s) {
        Overlay overlay = new Overlay();
        double ring = Math.max(6.0, 1.5 * s.resolution());
        for (int pose = 1; pose <= 2; pose++) {
            PointSet p = s.points(pose);
            for (Part part : s.parts()) {
                Roi roi = partRoi(s, pose, part.id());
                if (roi != null) {
                    roi.setName(String.format("%s part %d, slice %d", s.method(), part.id(), pose));
                    roi.setPosition(pose);
                    overlay.add(roi);
                }
            }
            for (Joint j : s.joints()) {
                Roi c = new OvalRoi(j.x(pose) - ring, j.y(pose) - ring, 2 * ring, 2 * ring);
                c.setStrokeColor(Color.BLACK);
                c.setStrokeWidth(2);
                c.setName(String.format("%s joint %d (parts %d-%d), slice %d", s.method(), j.id(), j.partA(),
                        j.partB(), pose));
                c.setPosition(pose);
                overlay.add(c);
            }
        }
        return overlay;
    }

    /**
     * The points of one part in one slice as a small transparent picture over
     * their bounding box: each point a dot in the part's colour, 3 px wide on
     * a dense hull (it covers the black pixels) and 5 px on a tracing. ImageJ's
     * point markers carry black borders, which drown a dense hull's colours.
     */
    private static Roi partRoi(Segmentation s, int pose, int id) {
        PointSet p = s.points(pose);
        int half = s.resolution() <= 1.5 ? 1 : 2;
        int minX = Integer.MAX_VALUE, minY = Integer.MAX_VALUE, maxX = Integer.MIN_VALUE, maxY = Integer.MIN_VALUE;
        for (int i = 0; i < p.size(); i++) {
            if (s.label(pose, i) == id) {
                minX = Math.min(minX, (int) p.x(i));
                minY = Math.min(minY, (int) p.y(i));
                maxX = Math.max(maxX, (int) p.x(i));
                maxY = Math.max(maxY, (int) p.y(i));
            }
        }
        if (minX == Integer.MAX_VALUE) {
            return null;
        }
        int ox = minX - half, oy = minY - half;
        int w = maxX - minX + 1 + 2 * half, h = maxY - minY + 1 + 2 * half;
        int argb = 0xFF000000 | Palette.rgb(id);
        int[] pixels = new int[w * h];
        for (int i = 0; i < p.size(); i++) {
            if (s.label(pose, i) != id) {
                continue;
            }
            int cx = (int) p.x(i) - ox, cy = (int) p.y(i) - oy;
            for (int dy = -half; dy <= half; dy++) {
                for (int dx = -half; dx <= half; dx++) {
                    if (half < 2 || dx * dx + dy * dy <= 5) {
                        pixels[(cy + dy) * w + cx + dx] = argb;
                    }
                }
            }
        }
        java.awt.image.BufferedImage img = new java.awt.image.BufferedImage(w, h,
                java.awt.image.BufferedImage.TYPE_INT_ARGB);
        img.setRGB(0, 0, w, h, pixels, 0, w);
        ImageRoi roi = new ImageRoi(ox, oy, img);
        roi.setZeroTransparent(false);
        roi.setStrokeColor(new Color(Palette.rgb(id)));
        return roi;
    }
}
