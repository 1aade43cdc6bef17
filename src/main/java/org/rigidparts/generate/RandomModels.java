package org.rigidparts.generate;

import java.util.Random;

/**
 * Articulated models drawn from a seed rather than from a catalogue: a tree
 * of 1 to {@code maxParts} elliptic parts (a chain, a star or a branching
 * tree), each child hanging from its parent's end or side. Lengths are in
 * units of about a pixel for an object some 100-300 px across; scale the
 * model for other sizes.
 */
public final class RandomModels {
    /** How the parts hang together. */
    public enum Topology { CHAIN, STAR, TREE }

    private RandomModels() {
    }

    public static ArticulatedModel draw(Random rng, int maxParts) {
        int n = 1 + rng.nextInt(maxParts);
        Topology topology = Topology.values()[rng.nextInt(Topology.values().length)];
        ArticulatedModel.Builder b = new ArticulatedModel.Builder("random-" + topology.name().toLowerCase(
                java.util.Locale.ROOT) + "-" + n);
        double[] half = new double[n], thick = new double[n];
        half[0] = 25 + 35 * rng.nextDouble();
        thick[0] = 8 + 22 * rng.nextDouble();
        b.root("part 1", new Ellipse(0, 0, half[0], thick[0], 0));
        for (int i = 1; i < n; i++) {
            int parent = topology == Topology.CHAIN ? i - 1 : topology == Topology.STAR ? 0 : rng.nextInt(i);
            half[i] = 12 + 38 * rng.nextDouble();
            thick[i] = 4 + Math.min(10, 0.6 * half[i]) * rng.nextDouble();
            double disc = 0.8 * Math.min(thick[i], thick[parent]);
            // the joint on the parent's outline: at one of its ends, or on a side
            double at = rng.nextDouble() * 2 * Math.PI;
            double jx, jy, rest;
            if (rng.nextBoolean()) {
                double end = rng.nextBoolean() ? 1 : -1;
                jx = end * 0.9 * half[parent];
                jy = 0;
                rest = end > 0 ? -30 + 60 * rng.nextDouble() : 150 + 60 * rng.nextDouble();
            } else {
                jx = 0.8 * half[parent] * StrictMath.cos(at);
                jy = 0.8 * thick[parent] * StrictMath.sin(at);
                rest = StrictMath.toDegrees(StrictMath.atan2(jy, jx));
            }
            int k = b.child("part " + (i + 1), parent, jx, jy, rest, disc,
                    new Ellipse(0.9 * half[i], 0, half[i], thick[i], 0));
            b.limits(k, -150, 150);
        }
        return b.build();
    }

    /**
     * A radius about the root's origin that holds the model in any pose: each
     * joint lies at most the sum of the joint offsets above it from the
     * origin, and each part at most its own reach from its joint.
     */
    public static double reach(ArticulatedModel model) {
        int n = model.partCount();
        double[] joint = new double[n];
        double most = 0;
        for (int i = 0; i < n; i++) {
            ArticulatedModel.PartSpec p = model.parts().get(i);
            double own = p.discRadius;
            for (PartShape e : p.shapes) {
                own = Math.max(own, e.reach());
            }
            joint[i] = p.parent < 0 ? 0 : joint[p.parent] + Math.hypot(p.jointX, p.jointY);
            most = Math.max(most, joint[i] + own);
        }
        return most;
    }
}
