package org.rigidparts.generate;

/** A filled ellipse in a part's own frame: centre, semi-axes and tilt (radians). */
public final class Ellipse implements PartShape {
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

    @Override
    public Ellipse scaled(double s) {
        return new Ellipse(cx * s, cy * s, a * s, b * s, tilt);
    }

    @Override
    public double reach() {
        return Math.hypot(cx, cy) + Math.max(a, b);
    }

    @Override
    public void paint(int[] owner, int width, int height, int label, double[] frame) {
        double c = frame[0], s = frame[1];
        double ex = c * cx - s * cy + frame[2];
        double ey = s * cx + c * cy + frame[3];
        double ang = frame[4] + tilt;
        double ca = StrictMath.cos(ang), sa = StrictMath.sin(ang);
        double r = Math.max(a, b);
        int x0 = Math.max(0, (int) Math.floor(ex - r)), x1 = Math.min(width - 1, (int) Math.ceil(ex + r));
        int y0 = Math.max(0, (int) Math.floor(ey - r)), y1 = Math.min(height - 1, (int) Math.ceil(ey + r));
        for (int y = y0; y <= y1; y++) {
            for (int x = x0; x <= x1; x++) {
                double dx = x - ex, dy = y - ey;
                double u = (ca * dx + sa * dy) / a;
                double v = (-sa * dx + ca * dy) / b;
                if (u * u + v * v <= 1.0) {
                    owner[y * width + x] = label;
                }
            }
        }
    }
}
