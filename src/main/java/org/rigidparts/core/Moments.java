package org.rigidparts.core;

/**
 * Centroid and orientation of a cluster from its central moments
 * (thesis eq. 3.1 and 3.2).
 */
public final class Moments {
    private final double cx;
    private final double cy;
    private final double mu20;
    private final double mu02;
    private final double mu11;

    private Moments(double cx, double cy, double mu20, double mu02, double mu11) {
        this.cx = cx;
        this.cy = cy;
        this.mu20 = mu20;
        this.mu02 = mu02;
        this.mu11 = mu11;
    }

    /** Moments of the points at {@code indices}. */
    public static Moments of(PointSet p, int[] indices) {
        int n = indices.length;
        double sx = 0, sy = 0;
        for (int i : indices) {
            sx += p.x(i);
            sy += p.y(i);
        }
        double cx = n == 0 ? Double.NaN : sx / n;
        double cy = n == 0 ? Double.NaN : sy / n;
        double m20 = 0, m02 = 0, m11 = 0;
        for (int i : indices) {
            double dx = p.x(i) - cx, dy = p.y(i) - cy;
            m20 += dx * dx; // thesis eq. 3.2, p = 2, q = 0
            m02 += dy * dy;
            m11 += dx * dy;
        }
        return new Moments(cx, cy, m20, m02, m11);
    }

    public static Moments of(PointSet p) {
        return of(p, IntList.range(p.size()));
    }

    public double centroidX() {
        return cx;
    }

    public double centroidY() {
        return cy;
    }

    /**
     * Angle of the principal (major) axis in (-pi/2, pi/2]. Thesis eq. 3.1 writes
     * the plain arctangent of the ratio; atan2 picks the major rather than the
     * minor axis when mu20 < mu02, and survives mu20 == mu02.
     */
    public double orientation() {
        return 0.5 * Math.atan2(2 * mu11, mu20 - mu02);
    }

    /** Ratio of minor to major variance, in [0, 1]; 1 means no preferred axis. */
    public double isotropy() {
        double tr = mu20 + mu02;
        double diff = Math.sqrt((mu20 - mu02) * (mu20 - mu02) + 4 * mu11 * mu11);
        double major = 0.5 * (tr + diff), minor = 0.5 * (tr - diff);
        return major <= 0 ? 1 : minor / major;
    }
}
