package org.rigidparts.feature;

import org.rigidparts.core.GridIndex;
import org.rigidparts.core.PointSet;

/** Some of a pose's object points, with their own coordinates and grid index. */
final class Subset {
    /** Indices into the pose's object points. */
    final int[] members;
    final PointSet points;
    final GridIndex index;

    private Subset(int[] members, PointSet points, double cellSize) {
        this.members = members;
        this.points = points;
        this.index = new GridIndex(points, Math.max(1.0, cellSize));
    }

    /** A subset whose points are already extracted: {@code points} are those of {@code members}. */
    static Subset ofPoints(PointSet points, int[] members, double cellSize) {
        return new Subset(members, points, cellSize);
    }

    Subset(PointSet object, int[] members, double cellSize) {
        this.members = members;
        this.points = object.subset(members);
        this.index = new GridIndex(points, Math.max(1.0, cellSize));
    }

    int size() {
        return members.length;
    }
}
