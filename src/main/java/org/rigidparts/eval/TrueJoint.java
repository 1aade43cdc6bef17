package org.rigidparts.eval;

/** A joint of the ground truth: the two parts it links, its centre in each pose, its disc radius. */
public final class TrueJoint {
    final int partA;
    final int partB;
    final double x1;
    final double y1;
    final double x2;
    final double y2;
    final double radius;

    public TrueJoint(int partA, int partB, double x1, double y1, double x2, double y2, double radius) {
        this.partA = partA;
        this.partB = partB;
        this.x1 = x1;
        this.y1 = y1;
        this.x2 = x2;
        this.y2 = y2;
        this.radius = radius;
    }

    public int partA() {
        return partA;
    }

    public int partB() {
        return partB;
    }

    public double x(int pose) {
        return pose == 1 ? x1 : x2;
    }

    public double y(int pose) {
        return pose == 1 ? y1 : y2;
    }

    public double radius() {
        return radius;
    }
}
