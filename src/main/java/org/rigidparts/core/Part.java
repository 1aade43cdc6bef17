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

    /**
     * The parts with their point counts taken from per-point labels, e.g.
     * over all input points after the pipeline worked on a thinned subset.
     */
    public static java.util.List<Part> recounted(java.util.List<Part> parts, int[] labels1, int[] labels2) {
        java.util.List<Part> out = new java.util.ArrayList<>();
        for (Part p : parts) {
            out.add(new Part(p.id, count(labels1, p.id), count(labels2, p.id), p.transform, p.residual));
        }
        return out;
    }

    private static int count(int[] labels, int k) {
        int c = 0;
        for (int l : labels) {
            c += l == k ? 1 : 0;
        }
        return c;
    }
}
