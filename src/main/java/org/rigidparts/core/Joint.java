package org.rigidparts.core;

/** A joint linking two parts, located in each pose. */
public final class Joint {
    private final int id;
    private final int partA;
    private final int partB;
    private final double x1;
    private final double y1;
    private final double x2;
    private final double y2;

    public Joint(int id, int partA, int partB, double x1, double y1, double x2, double y2) {
        this.id = id;
        this.partA = Math.min(partA, partB);
        this.partB = Math.max(partA, partB);
        this.x1 = x1;
        this.y1 = y1;
        this.x2 = x2;
        this.y2 = y2;
    }

    public int id() {
        return id;
    }

    /** The lower part id. */
    public int partA() {
        return partA;
    }

    /** The higher part id. */
    public int partB() {
        return partB;
    }

    public double x1() {
        return x1;
    }

    public double y1() {
        return y1;
    }

    public double x2() {
        return x2;
    }

    public double y2() {
        return y2;
    }

    /** x in pose 1 (slice 1) or pose 2. */
    public double x(int pose) {
        return pose == 1 ? x1 : x2;
    }

    public double y(int pose) {
        return pose == 1 ? y1 : y2;
    }
}
