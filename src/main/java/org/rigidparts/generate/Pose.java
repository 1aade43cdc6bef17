package org.rigidparts.generate;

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
