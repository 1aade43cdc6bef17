package org.rigidparts.generate;

import java.util.Random;

/**
 * Samplers of one part's shape, by family. A part's bone runs along +x from
 * its joint at the origin; a shape of {@code length} and {@code width} covers
 * the bone from a little behind the joint to its end, so that the joint lies
 * inside the part and the child's own disc covers the rest.
 */
public final class PartShapes {
    /** The shape families of issue 39. */
    public enum Family {
        ELLIPSE, RECTANGLE, ROUNDED_RECTANGLE, CONVEX_POLYGON, CONCAVE_POLYGON, ROD, TAPERED, NEAR_SYMMETRIC
    }

    /** Corners of each quarter circle of a rounded corner. */
    private static final int ARC_STEPS = 4;

    private PartShapes() {
    }

    public static PartShape sample(Family family, Random rng, double length, double width) {
        double back = 0.15 * width;
        switch (family) {
            case ELLIPSE:
                return new Ellipse((length - back) / 2, 0, (length + back) / 2, width / 2, 0);
            case RECTANGLE:
                return roundedRectangle(-back, length, width, 0);
            case ROUNDED_RECTANGLE:
                return roundedRectangle(-back, length, width, (0.2 + 0.3 * rng.nextDouble()) * width);
            case CONVEX_POLYGON:
                return polygon(rng, -back, length, width, 3 + rng.nextInt(6), false);
            case CONCAVE_POLYGON:
                return polygon(rng, -back, length, width, 5 + rng.nextInt(4), true);
            case ROD:
                // aspect at least 8
                return roundedRectangle(-back, length, Math.min(width, length / 8), 0);
            case TAPERED:
                return tapered(-back, length, width, (0.3 + 0.4 * rng.nextDouble()) * width);
            case NEAR_SYMMETRIC:
                return nearSymmetric(rng, -back, length, width);
            default:
                throw new IllegalArgumentException(family.toString());
        }
    }

    /** A rectangle from x0 to x1, {@code width} across, with corners of radius {@code radius} (0: sharp). */
    static Polygon roundedRectangle(double x0, double x1, double width, double radius) {
        double h = width / 2, r = Math.min(radius, Math.min(h, (x1 - x0) / 2));
        if (r <= 0) {
            return new Polygon(x0, -h, x1, -h, x1, h, x0, h);
        }
        double[] cx = {x1 - r, x1 - r, x0 + r, x0 + r}, cy = {-h + r, h - r, h - r, -h + r};
        double[] start = {-Math.PI / 2, 0, Math.PI / 2, Math.PI};
        double[] c = new double[2 * 4 * (ARC_STEPS + 1)];
        int k = 0;
        for (int q = 0; q < 4; q++) {
            for (int step = 0; step <= ARC_STEPS; step++) {
                double a = start[q] + step * (Math.PI / 2) / ARC_STEPS;
                c[k++] = cx[q] + r * StrictMath.cos(a);
                c[k++] = cy[q] + r * StrictMath.sin(a);
            }
        }
        return new Polygon(c);
    }

    /**
     * Corners at random angles around the ellipse that the bone spans, one
     * in each sector: on it for a convex polygon (corners of a convex curve
     * in angular order bound a convex polygon). For a concave one, every
     * other corner moves in past the line between its neighbours, 20-60 % of
     * the way from that line's middle to the centre, so that the polygon
     * turns inwards there. The first corner is the ellipse's end at the
     * joint, so that the part reaches back into its joint's disc.
     */
    static Polygon polygon(Random rng, double x0, double x1, double width, int corners, boolean concave) {
        double cx = (x0 + x1) / 2, a = (x1 - x0) / 2, b = width / 2;
        double step = 2 * Math.PI / corners;
        double[] c = new double[2 * corners];
        for (int k = 0; k < corners; k++) {
            double angle = Math.PI + (k == 0 ? 0 : step * (k - 0.35 + 0.7 * rng.nextDouble()));
            c[2 * k] = cx + a * StrictMath.cos(angle);
            c[2 * k + 1] = b * StrictMath.sin(angle);
        }
        for (int k = 1; concave && k < corners; k += 2) {
            int before = k - 1, after = (k + 1) % corners;
            double mx = (c[2 * before] + c[2 * after]) / 2, my = (c[2 * before + 1] + c[2 * after + 1]) / 2;
            double t = 0.2 + 0.4 * rng.nextDouble();
            c[2 * k] = mx + t * (cx - mx);
            c[2 * k + 1] = my + t * (0 - my);
        }
        return new Polygon(c);
    }

    /** Wide at the joint, {@code endWidth} at the far end, the far end rounded. */
    static Polygon tapered(double x0, double x1, double width, double endWidth) {
        double h0 = width / 2, h1 = endWidth / 2;
        double[] c = new double[2 * (4 + ARC_STEPS)];
        int k = 0;
        c[k++] = x0;
        c[k++] = -h0;
        double ex = x1 - h1;
        for (int step = 0; step <= ARC_STEPS + 1; step++) {
            double a = -Math.PI / 2 + step * Math.PI / (ARC_STEPS + 1);
            c[k++] = ex + h1 * StrictMath.cos(a);
            c[k++] = h1 * StrictMath.sin(a);
        }
        c[k++] = x0;
        c[k] = h0;
        return new Polygon(c);
    }

    /**
     * A rectangle whose only mark of direction is a small notch near one
     * end: turned end for end, it fits itself but for the notch.
     */
    static Polygon nearSymmetric(Random rng, double x0, double x1, double width) {
        double h = width / 2, len = x1 - x0;
        double at = x0 + (0.15 + 0.2 * rng.nextDouble()) * len, wide = 0.08 * len, deep = 0.25 * width;
        return new Polygon(x0, -h, x1, -h, x1, h, at + wide, h, at + wide / 2, h - deep, at, h, x0, h);
    }
}
