package org.rigidparts.core;

import java.util.Arrays;

/**
 * An immutable set of 2D points stored as two primitive coordinate arrays.
 * Points keep the order in which they were read, so that labels can be
 * reported per input point.
 */
public final class PointSet {
    private final double[] x;
    private final double[] y;

    public PointSet(double[] x, double[] y) {
        if (x.length != y.length) {
            throw new IllegalArgumentException("x and y must have the same length");
        }
        this.x = x.clone();
        this.y = y.clone();
    }

    /** Wraps the arrays without copying; only for callers that never touch them again. */
    static PointSet wrap(double[] x, double[] y) {
        return new PointSet(x, y, true);
    }

    private PointSet(double[] x, double[] y, boolean noCopy) {
        this.x = x;
        this.y = y;
    }

    /** The last silhouette asked for, kept: the refinement asks for the same one many times. */
    private volatile Silhouette silhouette;

    /**
     * The region this hull encloses with discs of the given radius (see
     * Silhouette), made once per radius asked for last.
     */
    public Silhouette silhouette(double radius) {
        Silhouette s = silhouette;
        if (s == null || s.radius() != radius) {
            s = new Silhouette(this, radius);
            silhouette = s;
        }
        return s;
    }

    public int size() {
        return x.length;
    }

    public double x(int i) {
        return x[i];
    }

    public double y(int i) {
        return y[i];
    }

    /** A copy of the x coordinates. */
    public double[] xs() {
        return x.clone();
    }

    /** A copy of the y coordinates. */
    public double[] ys() {
        return y.clone();
    }

    /** The points at the given indices, in that order. */
    public PointSet subset(int[] indices) {
        double[] sx = new double[indices.length];
        double[] sy = new double[indices.length];
        for (int k = 0; k < indices.length; k++) {
            sx[k] = x[indices[k]];
            sy[k] = y[indices[k]];
        }
        return wrap(sx, sy);
    }

    /** This set moved by a rigid transform. */
    public PointSet transformed(RigidTransform t) {
        double[] tx = new double[x.length];
        double[] ty = new double[x.length];
        for (int i = 0; i < x.length; i++) {
            tx[i] = t.applyX(x[i], y[i]);
            ty[i] = t.applyY(x[i], y[i]);
        }
        return wrap(tx, ty);
    }

    /** Axis-aligned bounds as {minX, minY, maxX, maxY}; all NaN for an empty set. */
    public double[] bounds() {
        if (x.length == 0) {
            return new double[] {Double.NaN, Double.NaN, Double.NaN, Double.NaN};
        }
        double minX = Double.POSITIVE_INFINITY, minY = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY, maxY = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < x.length; i++) {
            minX = Math.min(minX, x[i]);
            maxX = Math.max(maxX, x[i]);
            minY = Math.min(minY, y[i]);
            maxY = Math.max(maxY, y[i]);
        }
        return new double[] {minX, minY, maxX, maxY};
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof PointSet)) {
            return false;
        }
        PointSet p = (PointSet) o;
        return Arrays.equals(x, p.x) && Arrays.equals(y, p.y);
    }

    @Override
    public int hashCode() {
        return 31 * Arrays.hashCode(x) + Arrays.hashCode(y);
    }

    @Override
    public String toString() {
        return "PointSet[" + x.length + " points]";
    }
}
