package org.rigidparts.plugin;

import ij.gui.Line;
import ij.gui.Overlay;
import ij.gui.PointRoi;
import ij.gui.PolygonRoi;
import ij.gui.Roi;
import java.awt.Color;
import java.awt.Polygon;
import org.rigidparts.core.IntList;
import org.rigidparts.core.Moments;
import org.rigidparts.core.Part;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.PreparedPair;
import org.rigidparts.core.Segmentation;
import org.rigidparts.feature.FeatureResult;
import org.rigidparts.linear.LinearResult;
import org.rigidparts.render.PartColours;

/**
 * The optional overlays that show how a result came about, as the thesis's
 * figures do: for the feature method the reciprocal matches (grey) and the
 * RANSAC inliers (green) in each slice (Fig. 4.9, 4.10); for the linear
 * method each part's principal axis (Fig. 3.2) and the outline of every sub
 * cluster the tree divided into (Fig. 3.6).
 */
public final class DebugOverlay {
    private static final Color MATCH = new Color(0x999999);
    private static final Color INLIER = new Color(0x228833);
    private static final Color LEAF = new Color(0x777777);

    private DebugOverlay() {
    }

    public static void addFeature(Overlay overlay, FeatureResult r) {
        PreparedPair p = r.prepared();
        int[][] matches = {r.diagnostics().matchSource(), r.diagnostics().matchTarget()};
        int[][] inliers = {r.diagnostics().inlierSource(), r.diagnostics().inlierTarget()};
        for (int pose = 1; pose <= 2; pose++) {
            add(overlay, points(p.object(pose), matches[pose - 1], MATCH), "feature matches", pose);
            add(overlay, points(p.object(pose), inliers[pose - 1], INLIER), "RANSAC inliers", pose);
        }
    }

    public static void addLinear(Overlay overlay, LinearResult r) {
        Segmentation s = r.segmentation();
        PartColours colours = PartColours.of(s);
        for (int pose = 1; pose <= 2; pose++) {
            PointSet pts = s.points(pose);
            for (Part part : s.parts()) {
                int[] members = IntList.indicesOf(s.labels(pose), part.id());
                if (members.length < 2) {
                    continue;
                }
                Moments m = Moments.of(pts, members);
                double half = 0;
                for (int i : members) {
                    half = Math.max(half, Math.hypot(pts.x(i) - m.centroidX(), pts.y(i) - m.centroidY()));
                }
                double dx = half * Math.cos(m.orientation()), dy = half * Math.sin(m.orientation());
                Line axis = new Line(m.centroidX() - dx, m.centroidY() - dy, m.centroidX() + dx, m.centroidY() + dy);
                axis.setStrokeColor(new Color(colours.rgb(part.id())));
                axis.setStrokeWidth(1.5);
                add(overlay, axis, "linear axis part " + part.id(), pose);
            }
            int[] leaves = r.leaves(pose);
            int max = 0;
            for (int l : leaves) {
                max = Math.max(max, l);
            }
            for (int leaf = 1; leaf <= max; leaf++) {
                int[] members = IntList.indicesOf(leaves, leaf);
                if (members.length < 3) {
                    continue;
                }
                float[] x = new float[members.length], y = new float[members.length];
                for (int k = 0; k < members.length; k++) {
                    x[k] = (float) pts.x(members[k]);
                    y[k] = (float) pts.y(members[k]);
                }
                Polygon hull = new PolygonRoi(x, y, Roi.POLYGON).getConvexHull();
                Roi outline = new PolygonRoi(hull, Roi.POLYGON);
                outline.setStrokeColor(LEAF);
                add(overlay, outline, "linear sub cluster " + leaf, pose);
            }
        }
    }

    private static PointRoi points(PointSet p, int[] idx, Color c) {
        if (idx.length == 0) {
            return null;
        }
        float[] x = new float[idx.length], y = new float[idx.length];
        for (int k = 0; k < idx.length; k++) {
            x[k] = (float) p.x(idx[k]);
            y[k] = (float) p.y(idx[k]);
        }
        PointRoi roi = new PointRoi(x, y, idx.length);
        roi.setPointType(PointRoi.CROSSHAIR);
        roi.setStrokeColor(c);
        return roi;
    }

    private static void add(Overlay overlay, Roi roi, String name, int pose) {
        if (roi == null) {
            return;
        }
        roi.setName(name + ", slice " + pose);
        roi.setPosition(pose);
        overlay.add(roi);
    }

}
