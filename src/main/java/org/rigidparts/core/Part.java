package org.rigidparts.core;

/** One rigid part found in both poses, with its motion from pose 1 to pose 2. */
public final class Part {
    private final int id;
    private final int pointsInPose1;
    private final int pointsInPose2;
    private final RigidTransform transform;
    private final double residual;

    public Part(int id, int pointsInPose1, int pointsInPose2, RigidTransform transform, double residual) {
        this.id = id;
        this.pointsInPose1 = pointsInPose1;
        this.pointsInPose2 = pointsInPose2;
        this.transform = transform;
        this.residual = residual;
    }

    /** Label of the part, 1-based; the same in both poses. */
    public int id() {
        return id;
    }

    public int pointsInPose1() {
        return pointsInPose1;
    }

    public int pointsInPose2() {
        return pointsInPose2;
    }

    /** Rigid motion of the part from pose 1 to pose 2. */
    public RigidTransform transform() {
        return transform;
    }

    /** Symmetric mean squared nearest-neighbour distance after the motion, px^2. */
    public double residual() {
        return residual;
    }
}
