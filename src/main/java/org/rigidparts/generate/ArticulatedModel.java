package org.rigidparts.generate;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * A tree of rigid parts, each a union of filled shapes, joined by ball-joint discs, posed by forward
 * kinematics. Each non-root part hangs from a joint fixed in its parent's
 * frame; its own frame has the origin at that joint and its x axis along the
 * bone at the rest angle.
 */
public final class ArticulatedModel {
    /** One rigid part: its parent (-1 for the root), joint, rest angle and shapes. */
    public static final class PartSpec {
        final String name;
        final int parent;
        final double jointX;
        final double jointY;
        final double restAngle;
        final double discRadius;
        final List<PartShape> shapes;
        /** Range of the joint angle, degrees from rest, that keeps the object plausible. */
        double minDegrees = -100;
        double maxDegrees = 100;

        PartSpec(String name, int parent, double jointX, double jointY, double restAngle, double discRadius,
                List<PartShape> shapes) {
            this.name = name;
            this.parent = parent;
            this.jointX = jointX;
            this.jointY = jointY;
            this.restAngle = restAngle;
            this.discRadius = discRadius;
            this.shapes = Collections.unmodifiableList(new ArrayList<>(shapes));
        }

        public String name() {
            return name;
        }

        public int parent() {
            return parent;
        }

        public double discRadius() {
            return discRadius;
        }
    }

    private final String name;
    private final List<PartSpec> parts;

    private ArticulatedModel(String name, List<PartSpec> parts) {
        this.name = name;
        this.parts = Collections.unmodifiableList(parts);
    }

    public String name() {
        return name;
    }

    public List<PartSpec> parts() {
        return parts;
    }

    public int partCount() {
        return parts.size();
    }

    /** A copy with every length multiplied by {@code s}. */
    public ArticulatedModel scaled(double s) {
        List<PartSpec> out = new ArrayList<>();
        for (PartSpec p : parts) {
            List<PartShape> shapes = new ArrayList<>();
            for (PartShape e : p.shapes) {
                shapes.add(e.scaled(s));
            }
            PartSpec q = new PartSpec(p.name, p.parent, p.jointX * s, p.jointY * s, p.restAngle, p.discRadius * s,
                    shapes);
            q.minDegrees = p.minDegrees;
            q.maxDegrees = p.maxDegrees;
            out.add(q);
        }
        return new ArticulatedModel(name, out);
    }

    /** Builds a model part by part; parents must be added before their children. */
    public static final class Builder {
        private final String name;
        private final List<PartSpec> parts = new ArrayList<>();

        public Builder(String name) {
            this.name = name;
        }

        /** Adds the root part; returns its index. */
        public int root(String partName, PartShape... shapes) {
            if (!parts.isEmpty()) {
                throw new IllegalStateException("the root must be the first part");
            }
            parts.add(new PartSpec(partName, -1, 0, 0, 0, 0, java.util.Arrays.asList(shapes)));
            return 0;
        }

        /**
         * Adds a part hanging from a joint at (jx, jy) in the parent's frame, with
         * its bone at {@code restDegrees} from the parent's x axis.
         */
        public int child(String partName, int parent, double jx, double jy, double restDegrees, double discRadius,
                PartShape... shapes) {
            if (parent < 0 || parent >= parts.size()) {
                throw new IllegalArgumentException("unknown parent " + parent);
            }
            parts.add(new PartSpec(partName, parent, jx, jy, StrictMath.toRadians(restDegrees), discRadius,
                    java.util.Arrays.asList(shapes)));
            return parts.size() - 1;
        }

        /** Limits the joint angle of {@code part}, in degrees from its rest angle. */
        public Builder limits(int part, double minDegrees, double maxDegrees) {
            parts.get(part).minDegrees = minDegrees;
            parts.get(part).maxDegrees = maxDegrees;
            return this;
        }

        public ArticulatedModel build() {
            return new ArticulatedModel(name, new ArrayList<>(parts));
        }
    }
}
