package org.rigidparts.core;

/**
 * A 2D rigid motion p' = R(angle) p + t. Immutable. Never scales or shears:
 * the parts of an articulated object are rigid (thesis 1.2).
 */
public final class RigidTransform {
    public static final RigidTransform IDENTITY = new RigidTransform(0, 0, 0);

    private final double angle;
    private final double tx;
    private final double ty;
    private final double cos;
    private final double sin;

    public RigidTransform(double angle, double tx, double ty) {
        this.angle = normalizeAngle(angle);
        this.tx = tx;
        this.ty = ty;
        this.cos = Math.cos(this.angle);
        this.sin = Math.sin(this.angle);
    }

    /** Rotation by {@code angle} about the pivot (px, py). */
    public static RigidTransform rotationAbout(double angle, double px, double py) {
        double c = Math.cos(angle), s = Math.sin(angle);
        return new RigidTransform(angle, px - (c * px - s * py), py - (s * px + c * py));
    }

    /** Angle in radians, in (-pi, pi]. */
    public double angle() {
        return angle;
    }

    public double angleDegrees() {
        return Math.toDegrees(angle);
    }

    public double tx() {
        return tx;
    }

    public double ty() {
        return ty;
    }

    public double applyX(double x, double y) {
        return cos * x - sin * y + tx;
    }

    public double applyY(double x, double y) {
        return sin * x + cos * y + ty;
    }

    /** The transform that applies {@code first}, then this. */
    public RigidTransform after(RigidTransform first) {
        double ntx = applyX(first.tx, first.ty);
        double nty = applyY(first.tx, first.ty);
        return new RigidTransform(angle + first.angle, ntx, nty);
    }

    public RigidTransform inverse() {
        // p = R^T (p' - t)
        double itx = -(cos * tx + sin * ty);
        double ity = -(-sin * tx + cos * ty);
        return new RigidTransform(-angle, itx, ity);
    }

    /**
     * The point that {@code a} and {@code b} move alike, a(j) = b(j): the fixed
     * point of b^-1 a, or null when the two differ in angle by less than
     * {@code minAngle} radians (then the point is ill-defined).
     */
    public static double[] commonPoint(RigidTransform a, RigidTransform b, double minAngle) {
        RigidTransform rel = b.inverse().after(a);
        double angle = rel.angle();
        if (Math.abs(angle) < minAngle) {
            return null;
        }
        // solve (I - R) j = t
        double c = Math.cos(angle), s = Math.sin(angle);
        double det = (1 - c) * (1 - c) + s * s;
        return new double[] {((1 - c) * rel.tx() - s * rel.ty()) / det, (s * rel.tx() + (1 - c) * rel.ty()) / det};
    }

    static double normalizeAngle(double a) {
        if (a > -Math.PI && a <= Math.PI) {
            return a; // the remainder below would give a itself, only slower
        }
        // A turn added to an angle lands here often. Within +-7 rad the remainder takes away one
        // full turn, and that subtraction is exact (Sterbenz), so it equals the remainder's result.
        if (a > Math.PI && a <= 7.0) {
            return a - 2 * Math.PI;
        }
        if (a <= -Math.PI && a >= -7.0) {
            double r = a + 2 * Math.PI;
            return r == 0 ? -0.0 : r; // a zero remainder keeps the sign of a
        }
        double r = Math.IEEEremainder(a, 2 * Math.PI);
        return r <= -Math.PI ? r + 2 * Math.PI : r;
    }

    @Override
    public String toString() {
        return String.format(java.util.Locale.ROOT, "RigidTransform[angle=%.3f deg, t=(%.3f, %.3f)]",
                angleDegrees(), tx, ty);
    }
}
