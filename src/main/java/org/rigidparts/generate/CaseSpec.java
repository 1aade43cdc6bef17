package org.rigidparts.generate;

/** Everything needed to draw one test case: a model in two poses, the sampling, noise and seed. */
public final class CaseSpec {
    final String name;
    final String description;
    final ArticulatedModel model;
    final Pose pose1;
    final Pose pose2;
    final Sampling sampling;
    final int specks;
    final long seed;

    public CaseSpec(String name, String description, ArticulatedModel model, Pose pose1, Pose pose2,
            Sampling sampling, int specks, long seed) {
        this.name = name;
        this.description = description;
        this.model = model;
        this.pose1 = pose1;
        this.pose2 = pose2;
        this.sampling = sampling;
        this.specks = specks;
        this.seed = seed;
    }

    public String name() {
        return name;
    }

    public String description() {
        return description;
    }

    public ArticulatedModel model() {
        return model;
    }

    public Sampling sampling() {
        return sampling;
    }
}
