package org.rigidparts.feature;

import org.rigidparts.core.DistanceBound;
import org.rigidparts.core.GridIndex;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RegionGrowing;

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

    /** See {@link #links}; null until made. */
    private volatile RegionGrowing.Links links;

    /**
     * The neighbours of each point within {@code radius}, made now if not
     * yet (see RegionGrowing.Links): for subsets grown over many times, as
     * RANSAC's are.
     */
    RegionGrowing.Links links(double radius) {
        RegionGrowing.Links l = links;
        if (l == null || l.radius() != radius) {
            l = RegionGrowing.Links.of(points, index, radius);
            links = l;
        }
        return l;
    }

    /** Components of the masked points under {@code radius}, by the links when {@link #links} made them. */
    RegionGrowing.Components grow(double radius, boolean[] mask) {
        RegionGrowing.Links l = links;
        return l != null && l.radius() == radius ? RegionGrowing.grow(l, mask)
                : RegionGrowing.grow(points, index, radius, mask);
    }

    /**
     * The sizes of {@link #grow}'s components, in its order; by the links
     * when {@link #links} made them, which clears the mask.
     */
    int[] componentSizes(double radius, boolean[] mask) {
        RegionGrowing.Links l = links;
        if (l != null && l.radius() == radius) {
            return RegionGrowing.componentSizes(l, mask);
        }
        RegionGrowing.Components c = RegionGrowing.grow(points, index, radius, mask);
        int[] sizes = new int[c.count()];
        for (int k = 0; k < sizes.length; k++) {
            sizes[k] = c.size(k);
        }
        return sizes;
    }

    /** Cells of the distance bounds per unit of their cap: finer cells bound more tightly and cost more to fill. */
    static final double BOUND_CELLS_PER_CAP = 4;

    /** The last bounds made, for one cap; a search asks for one cap only. */
    private volatile DistanceBound bound;

    /** Distance bounds to these points for the given cap (see DistanceBound), made on first use. */
    DistanceBound bound(double cap) {
        DistanceBound b = bound;
        if (b == null || b.cap() != cap) {
            b = new DistanceBound(points, cap, cap / BOUND_CELLS_PER_CAP);
            bound = b;
        }
        return b;
    }

    /**
     * The bounds for this cap if {@link #bound} made them, else null: a
     * subset asked once or twice answers faster by queries than by filling
     * a raster first.
     */
    DistanceBound boundIfMade(double cap) {
        DistanceBound b = bound;
        return b != null && b.cap() == cap ? b : null;
    }

    int size() {
        return members.length;
    }
}
