package org.rigidparts.render;

import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;

/**
 * Sizes of what is drawn over a result, in image pixels, shared by the ImageJ
 * overlay and the saved figure: they grow with the object's extent beyond
 * 400 px, so that an object a few thousand pixels wide, seen whole, still
 * shows its lines, rings and numbers, and they follow the hull's spacing so
 * that a sparse tracing's dots can be seen.
 */
public final class FigureScale {
    /** Extent, px, up to which sizes are those of a 1:1 view. */
    static final double UNIT_EXTENT = 400;

    private final double unit;
    private final double resolution;

    private FigureScale(double unit, double resolution) {
        this.unit = unit;
        this.resolution = resolution;
    }

    public static FigureScale of(Segmentation s) {
        double[] box = bounds(s);
        double extent = Math.max(box[2] - box[0], box[3] - box[1]);
        return new FigureScale(Math.max(1, extent / UNIT_EXTENT), s.resolution());
    }

    /** {minX, minY, maxX, maxY} of the points of both poses; zeros when there are none. */
    public static double[] bounds(Segmentation s) {
        double[] box = empty();
        extend(box, s, 1, -1);
        extend(box, s, 2, -1);
        return box[0] > box[2] ? new double[4] : box;
    }

    /** {minX, minY, maxX, maxY} of part {@code id}'s points in one pose; null when it has none there. */
    public static double[] bounds(Segmentation s, int pose, int id) {
        double[] box = empty();
        extend(box, s, pose, id);
        return box[0] > box[2] ? null : box;
    }

    private static double[] empty() {
        return new double[] {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY,
            Double.NEGATIVE_INFINITY};
    }

    /** Grows {@code box} over the points of one pose with label {@code id}, or all of them for -1. */
    private static void extend(double[] box, Segmentation s, int pose, int id) {
        PointSet p = s.points(pose);
        for (int i = 0; i < p.size(); i++) {
            if (id < 0 || s.label(pose, i) == id) {
                box[0] = Math.min(box[0], p.x(i));
                box[1] = Math.min(box[1], p.y(i));
                box[2] = Math.max(box[2], p.x(i));
                box[3] = Math.max(box[3], p.y(i));
            }
        }
    }

    /** How many times the sizes of a 1:1 view of a small object. */
    public double unit() {
        return unit;
    }

    /** Width of lines and ring strokes, px. */
    public float strokeWidth() {
        return (float) (1.5 * unit);
    }

    /** Size of part and joint numbers, px. */
    public int fontSize() {
        return (int) Math.round(12 * unit);
    }

    /** Radius of a joint's ring, px: at least a limb's typical spacing. */
    public double ringRadius() {
        return Math.max(6 * unit, 1.5 * resolution);
    }

    /** Diameter of a hull point's dot, px: a pixel on a dense hull, more on a tracing, more zoomed out. */
    public double dotDiameter() {
        return Math.max(unit, Math.min(6.0, 0.6 * resolution) * unit);
    }

    /** Where part {@code id}'s number goes in one pose: the mean of its points there. */
    public double[] labelPosition(Segmentation s, int pose, int id) {
        PointSet p = s.points(pose);
        double sx = 0, sy = 0;
        int n = 0;
        for (int i = 0; i < p.size(); i++) {
            if (s.label(pose, i) == id) {
                sx += p.x(i);
                sy += p.y(i);
                n++;
            }
        }
        return n == 0 ? new double[] {Double.NaN, Double.NaN} : new double[] {sx / n + 0.5, sy / n + 0.5};
    }
}
