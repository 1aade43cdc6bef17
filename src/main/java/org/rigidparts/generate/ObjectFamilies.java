package org.rigidparts.generate;

import java.util.Locale;
import java.util.Random;

/**
 * Random articulated objects by family (issue 39): trees of 1-16 parts of
 * one shape family each, tools whose two long parts cross at a pivot, and
 * bodies with 6-10 short legs. Lengths are in units of about a pixel for an
 * object some 200-400 px across; scale the model to the size wanted.
 */
public final class ObjectFamilies {
    /** The object families of the benchmark. */
    public enum Family {
        ELLIPSES(PartShapes.Family.ELLIPSE),
        RECTANGLES(PartShapes.Family.RECTANGLE, PartShapes.Family.ROUNDED_RECTANGLE),
        POLYGONS(PartShapes.Family.CONVEX_POLYGON, PartShapes.Family.CONCAVE_POLYGON),
        RODS(PartShapes.Family.ROD),
        TAPERED(PartShapes.Family.TAPERED),
        NEAR_SYMMETRIC(PartShapes.Family.NEAR_SYMMETRIC),
        /** Their own shapes: see {@link ObjectFamilies#tool}. */
        TOOLS,
        /** The legs' shapes; the body is an ellipse or a rounded rectangle. */
        LEGGED(PartShapes.Family.ELLIPSE, PartShapes.Family.ROD, PartShapes.Family.TAPERED);

        final PartShapes.Family[] shapes;

        Family(PartShapes.Family... shapes) {
            this.shapes = shapes;
        }

        public String label() {
            return name().toLowerCase(Locale.ROOT).replace('_', '-');
        }
    }

    /** How the parts of a tree hang together. */
    enum Topology { CHAIN, STAR, TREE }

    /** Most parts of a tree. */
    static final int MAX_PARTS = 16;
    /** Range of every joint angle, degrees from rest. */
    static final double JOINT_RANGE = 150;

    private ObjectFamilies() {
    }

    public static ArticulatedModel draw(Family family, Random rng) {
        switch (family) {
            case TOOLS:
                return tool(rng);
            case LEGGED:
                return legged(rng);
            default:
                return tree(family, rng);
        }
    }

    /** 1 to 16 parts, mostly 2 to 8, as a chain, a star or a branching tree, joined at ends and mid-part. */
    static ArticulatedModel tree(Family family, Random rng) {
        int n = Math.min(MAX_PARTS, 1 + rng.nextInt(3) + rng.nextInt(6) + (rng.nextDouble() < 0.2 ? rng.nextInt(9) : 0));
        Topology topology = Topology.values()[rng.nextInt(Topology.values().length)];
        ArticulatedModel.Builder b = new ArticulatedModel.Builder(family.label() + "-" + topology.name()
                .toLowerCase(Locale.ROOT) + "-" + n);
        double[] length = new double[n], width = new double[n];
        length[0] = 60 + 60 * rng.nextDouble();
        width[0] = width(family, rng, length[0], 16 + 24 * rng.nextDouble());
        b.root("part 1", shape(family, rng, length[0], width[0]));
        for (int i = 1; i < n; i++) {
            int parent = topology == Topology.CHAIN ? i - 1 : topology == Topology.STAR ? 0 : rng.nextInt(i);
            length[i] = 30 + 60 * rng.nextDouble();
            width[i] = width(family, rng, length[i], 8 + Math.min(22, 0.5 * length[i]) * rng.nextDouble());
            double jx, jy, rest;
            if (rng.nextDouble() < 0.6) {
                // at the parent's far end, carrying on within 60 degrees
                jx = length[parent];
                jy = 0;
                rest = -60 + 120 * rng.nextDouble();
            } else {
                // mid-part, on one side, pointing away from it
                double side = rng.nextBoolean() ? 1 : -1;
                jx = (0.25 + 0.5 * rng.nextDouble()) * length[parent];
                jy = side * 0.4 * width[parent];
                rest = side * (60 + 60 * rng.nextDouble());
            }
            double disc = 0.45 * Math.min(width[i], width[parent]);
            int k = b.child("part " + (i + 1), parent, jx, jy, rest, disc, shape(family, rng, length[i], width[i]));
            b.limits(k, -JOINT_RANGE, JOINT_RANGE);
        }
        return b.build();
    }

    /** A part's width: a rod's follows from its length, an aspect of 8 to 14. */
    private static double width(Family family, Random rng, double length, double width) {
        return family == Family.RODS ? length / (8 + 6 * rng.nextDouble()) : width;
    }

    private static PartShape shape(Family family, Random rng, double length, double width) {
        return PartShapes.sample(family.shapes[rng.nextInt(family.shapes.length)], rng, length, width);
    }

    /**
     * Pliers, scissors or a clamp: two long parts that cross at a pivot in
     * the middle of both, each a jaw on one side and a handle on the other;
     * a clamp adds a third part at the end of one handle. The second handle
     * is 60-80 % as long as the first, as a pair of scissors has a small and
     * a large ring: two congruent parts that cross at one pivot fit the
     * second pose just as well swapped, so no reading of the pixels could
     * tell which is which.
     */
    static ArticulatedModel tool(Random rng) {
        int kind = rng.nextInt(3);
        String[] names = {"pliers", "scissors", "clamp"};
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("tools-" + names[kind]);
        double jaw = 40 + 50 * rng.nextDouble(), handle = 60 + 60 * rng.nextDouble();
        double width = kind == 1 ? 8 + 6 * rng.nextDouble() : 12 + 10 * rng.nextDouble();
        int root = b.root("first", toolPart(kind, rng, jaw, handle, width));
        double shorter = (0.6 + 0.2 * rng.nextDouble()) * handle;
        int second = b.child("second", root, 0, 0, 12 + 20 * rng.nextDouble(), 0.4 * width,
                toolPart(kind, rng, jaw, shorter, width));
        b.limits(second, -JOINT_RANGE, JOINT_RANGE);
        if (kind == 2) {
            double len = 30 + 30 * rng.nextDouble();
            int third = b.child("screw", root, -handle, 0, 150 + 60 * rng.nextDouble(), 0.4 * width,
                    PartShapes.roundedRectangle(-0.15 * width, len, 0.7 * width, 0.2 * width));
            b.limits(third, -JOINT_RANGE, JOINT_RANGE);
        }
        return b.build();
    }

    /** One long part of a tool: its jaw towards +x from the pivot, its handle towards -x. */
    private static PartShape toolPart(int kind, Random rng, double jaw, double handle, double width) {
        if (kind == 1) {
            // a blade that narrows to its point, and a handle of the blade's width
            return new Polygon(-handle, -width / 2, 0, -width / 2, jaw, -0.1 * width, jaw, 0.1 * width, 0, width / 2,
                    -handle, width / 2);
        }
        return PartShapes.roundedRectangle(-handle, jaw, width, (0.1 + 0.3 * rng.nextDouble()) * width);
    }

    /** A body with 6 to 10 short legs along both sides. */
    static ArticulatedModel legged(Random rng) {
        int legs = 6 + rng.nextInt(5);
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("legged-" + legs);
        double length = 120 + 80 * rng.nextDouble(), width = 40 + 30 * rng.nextDouble();
        b.root("body", rng.nextBoolean() ? new Ellipse(0, 0, length / 2, width / 2, 0)
                : PartShapes.roundedRectangle(-length / 2, length / 2, width, 0.3 * width));
        PartShapes.Family kind = Family.LEGGED.shapes[rng.nextInt(Family.LEGGED.shapes.length)];
        for (int k = 0; k < legs; k++) {
            double side = k % 2 == 0 ? 1 : -1;
            int pair = k / 2, pairs = (legs + 1) / 2;
            double x = -0.4 * length + 0.8 * length * (pair + 0.5) / pairs + (rng.nextDouble() - 0.5) * 0.05 * length;
            // just inside the outline, which an ellipse's is the narrower of the two bodies
            double u = 2 * x / length;
            double y = side * 0.45 * width * Math.sqrt(Math.max(0, 1 - u * u));
            double leg = 25 + 25 * rng.nextDouble();
            double thick = kind == PartShapes.Family.ROD ? leg / (8 + 6 * rng.nextDouble()) : 6 + 6 * rng.nextDouble();
            int i = b.child("leg " + (k + 1), 0, x, y, side * (70 + 40 * rng.nextDouble()), 0.45 * thick,
                    PartShapes.sample(kind, rng, leg, thick));
            b.limits(i, -JOINT_RANGE, JOINT_RANGE);
        }
        return b.build();
    }
}
