package org.rigidparts.linear;

import org.rigidparts.core.IntList;
import org.rigidparts.core.Moments;
import org.rigidparts.core.PointSet;

/**
 * Splits a cluster along its secondary axis: the line through the centroid
 * perpendicular to the principal axis (thesis 3.2, 3.5.4).
 */
final class AxisDivider {
    private AxisDivider() {
    }

    /**
     * Returns {left, right}. A point's side is the sign of its offset along the
     * principal axis direction (cos theta, sin theta); theta lies in (-90, 90]
     * degrees, so "left" is the side of smaller x after the thesis's alignment.
     * Points on the divider go left, as in the thesis's code (3.5.4).
     */
    static int[][] split(PointSet points, int[] cluster) {
        Moments m = Moments.of(points, cluster);
        double ux = Math.cos(m.orientation()), uy = Math.sin(m.orientation());
        IntList left = new IntList(cluster.length), right = new IntList(cluster.length);
        for (int i : cluster) {
            double s = (points.x(i) - m.centroidX()) * ux + (points.y(i) - m.centroidY()) * uy;
            if (s <= 1e-9) {
                left.add(i);
            } else {
                right.add(i);
            }
        }
        return new int[][] {left.toArray(), right.toArray()};
    }
}
