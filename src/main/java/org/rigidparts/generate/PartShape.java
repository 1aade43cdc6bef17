package org.rigidparts.generate;

/**
 * A filled shape in a part's own frame (x along the bone from its joint).
 * The renderer places it with the part's world frame, {cos, sin, tx, ty,
 * angle}, and it marks the pixels whose centres it covers.
 */
public interface PartShape {
    /** Sets {@code owner[y * width + x] = label} for every pixel centre the placed shape covers. */
    void paint(int[] owner, int width, int height, int label, double[] frame);

    /** The farthest point of the shape from the part's origin. */
    double reach();

    /** The same shape with every length multiplied by {@code s}. */
    PartShape scaled(double s);
}
