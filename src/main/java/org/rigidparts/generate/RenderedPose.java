package org.rigidparts.generate;

import org.rigidparts.core.HullPixels;
import org.rigidparts.core.PointSet;

/** One pose drawn as hull points, with the true part of every point and the true joints. */
public final class RenderedPose {
    private final int width;
    private final int height;
    private final int[] pointX;
    private final int[] pointY;
    private final int[] truth;
    private final double[][] joints;
    /** The pixels of the image, row by row, where they are not just the points (a filled pose); else null. */
    private final boolean[] image;

    RenderedPose(int width, int height, int[] pointX, int[] pointY, int[] truth, double[][] joints,
            boolean[] image) {
        this.width = width;
        this.height = height;
        this.pointX = pointX;
        this.pointY = pointY;
        this.truth = truth;
        this.joints = joints;
        this.image = image;
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    public int size() {
        return pointX.length;
    }

    public int x(int i) {
        return pointX[i];
    }

    public int y(int i) {
        return pointY[i];
    }

    /** True part label of point i (1-based part index), 0 for a noise speck. */
    public int truth(int i) {
        return truth[i];
    }

    /** Joint k as {x, y, discRadius, childPart}; the joint of part c is row c-2 for a tree in order. */
    public double[][] joints() {
        double[][] copy = new double[joints.length][];
        for (int i = 0; i < joints.length; i++) {
            copy[i] = joints[i].clone();
        }
        return copy;
    }

    public PointSet points() {
        double[] x = new double[pointX.length];
        double[] y = new double[pointY.length];
        for (int i = 0; i < x.length; i++) {
            x[i] = pointX[i];
            y[i] = pointY[i];
        }
        return new PointSet(x, y);
    }

    /** The pixels its image shows: the whole silhouette of a filled pose, else its points. */
    public PointSet drawn() {
        return image == null ? points() : HullPixels.pixels(image, width);
    }
}
