package org.rigidparts.generate;

import java.util.function.IntUnaryOperator;
import org.rigidparts.core.RigidTransform;

/**
 * Where a model stands: the root's position and angle, and each joint's
 * angle relative to its rest angle, in degrees. Index 0 of the joint angles
 * belongs to the root and is ignored.
 */
public final class Pose {
    final double rootX;
    final double rootY;
    final double rootDegrees;
    final double[] jointDegrees;

    public Pose(double rootX, double rootY, double rootDegrees, double... jointDegrees) {
        this.rootX = rootX;
        this.rootY = rootY;
        this.rootDegrees = rootDegrees;
        this.jointDegrees = jointDegrees.clone();
    }

    public double jointDegrees(int part) {
        return part < jointDegrees.length ? jointDegrees[part] : 0;
    }

    /**
     * The motion from this pose to {@code later} of each label (index: the
     * label; 0 holds the identity): a part's frame there after the inverse of
     * its frame here, the label's lowest-numbered part giving it.
     */
    RigidTransform[] motionsTo(Pose later, ArticulatedModel model, IntUnaryOperator labelOf) {
        double[][] f1 = partFrames(model), f2 = later.partFrames(model);
        int labels = 0;
        for (int i = 0; i < f1.length; i++) {
            labels = Math.max(labels, labelOf.applyAsInt(i));
        }
        RigidTransform[] out = new RigidTransform[labels + 1];
        out[0] = RigidTransform.IDENTITY;
        for (int i = f1.length - 1; i >= 0; i--) {
            out[labelOf.applyAsInt(i)] = transform(f2[i]).after(transform(f1[i]).inverse());
        }
        return out;
    }

    /** A part frame {cos, sin, x, y, angle} as the motion from part coordinates to the canvas. */
    private static RigidTransform transform(double[] frame) {
        return new RigidTransform(frame[4], frame[2], frame[3]);
    }

    /** World transforms of every part as {cos, sin, tx, ty} rows, by forward kinematics. */
    double[][] partFrames(ArticulatedModel model) {
        int n = model.partCount();
        double[][] f = new double[n][];
        for (int i = 0; i < n; i++) {
            ArticulatedModel.PartSpec p = model.parts().get(i);
            if (p.parent < 0) {
                double a = StrictMath.toRadians(rootDegrees);
                f[i] = new double[] {StrictMath.cos(a), StrictMath.sin(a), rootX, rootY, a};
            } else {
                double[] pf = f[p.parent];
                double jx = pf[0] * p.jointX - pf[1] * p.jointY + pf[2];
                double jy = pf[1] * p.jointX + pf[0] * p.jointY + pf[3];
                double a = pf[4] + p.restAngle + StrictMath.toRadians(jointDegrees(i));
                f[i] = new double[] {StrictMath.cos(a), StrictMath.sin(a), jx, jy, a};
            }
        }
        return f;
    }
}
