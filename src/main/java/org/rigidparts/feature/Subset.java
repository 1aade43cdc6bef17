package org.rigidparts.feature;

import org.rigidparts.core.GridIndex;
import org.rigidparts.core.PointSet;

/** Some of a pose's object points, with their own coordinates and grid index. */
final class Subset {
    /** Indices into the pose's object points. */
    final int[] members;
    final PointSet points;
    final GridIndex index;

    /** A subset whose points are already extracted. */
    Subset(PointSet points, int[] members, double cellSize, boolean extracted) {
        this.members = members;
        this.points = points;
        this.index = new GridIndex(points, Math.max(1.0, cellSize));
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
