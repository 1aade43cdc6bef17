package org.rigidparts.generate;

/** A filled ellipse in a part's own frame: centre, semi-axes and tilt (radians). */
public final class Ellipse {
    final double cx;
    final double cy;
    final double a;
    final double b;
    final double tilt;

    public Ellipse(double cx, double cy, double a, double b, double tilt) {
        this.cx = cx;
        this.cy = cy;
        this.a = a;
        this.b = b;
        this.tilt = tilt;
    }

    public static Ellipse circle(double cx, double cy, double r) {
        return new Ellipse(cx, cy, r, r, 0);
    }

    Ellipse scaled(double s) {
        return new Ellipse(cx * s, cy * s, a * s, b * s, tilt);
    }
}
