package org.rigidparts.core;

import java.util.Collections;
import java.util.List;

/**
 * The result of either pipeline: a part label for every input point of each
 * pose (0 = unassigned or noise, k = part k in both poses), the parts with
 * their motions, and the joints.
 */
public final class Segmentation {
    private final String method;
    private final PointSet pose1;
    private final PointSet pose2;
    private final int[] labels1;
    private final int[] labels2;
    private final List<Part> parts;
    private final List<Joint> joints;
    private final double resolution;

    public Segmentation(String method, PointSet pose1, PointSet pose2, int[] labels1, int[] labels2,
            List<Part> parts, List<Joint> joints, double resolution) {
        if (labels1.length != pose1.size() || labels2.length != pose2.size()) {
            throw new IllegalArgumentException("one label per point is required");
        }
        this.method = method;
        this.pose1 = pose1;
        this.pose2 = pose2;
        this.labels1 = labels1.clone();
        this.labels2 = labels2.clone();
        this.parts = Collections.unmodifiableList(new java.util.ArrayList<>(parts));
        this.joints = Collections.unmodifiableList(new java.util.ArrayList<>(joints));
        this.resolution = resolution;
    }

    /** Name of the pipeline that produced this result, e.g. "linear". */
    public String method() {
        return method;
    }

    /** The input points of pose 1 or 2. */
    public PointSet points(int pose) {
        return pose == 1 ? pose1 : pose2;
    }

    /** A copy of the labels of pose 1 or 2, one per input point. */
    public int[] labels(int pose) {
        return pose == 1 ? labels1.clone() : labels2.clone();
    }

    public int label(int pose, int point) {
        return pose == 1 ? labels1[point] : labels2[point];
    }

    public List<Part> parts() {
        return parts;
    }

    public List<Joint> joints() {
        return joints;
    }

    /** The estimated resolution (median nearest-neighbour distance) used to derive parameters. */
    public double resolution() {
        return resolution;
    }

    public Part part(int id) {
        for (Part p : parts) {
            if (p.id() == id) {
                return p;
            }
        }
        return null;
    }
}
