package org.rigidparts.generate;

/**
 * Everything needed to draw one test case: a model in two poses, the
 * sampling and its style, noise, seed, and the true part of each model part
 * (parts whose joint did not move are one rigid part to two poses).
 */
public final class CaseSpec {
    final String name;
    final String description;
    final ArticulatedModel model;
    final Pose pose1;
    final Pose pose2;
    final Sampling sampling;
    final int specks;
    final long seed;
    final SamplingStyle style;
    /** The true label of each model part (index 0: the root), 1-based; null for one label per part. */
    final int[] partLabels;

    public CaseSpec(String name, String description, ArticulatedModel model, Pose pose1, Pose pose2,
            Sampling sampling, int specks, long seed) {
        this(name, description, model, pose1, pose2, sampling, specks, seed, SamplingStyle.PLAIN, null);
    }

    public CaseSpec(String name, String description, ArticulatedModel model, Pose pose1, Pose pose2,
            Sampling sampling, int specks, long seed, SamplingStyle style, int[] partLabels) {
        if (partLabels != null && partLabels.length != model.partCount()) {
            throw new IllegalArgumentException("one true label per part is needed: " + partLabels.length);
        }
        this.name = name;
        this.description = description;
        this.model = model;
        this.pose1 = pose1;
        this.pose2 = pose2;
        this.sampling = sampling;
        this.specks = specks;
        this.seed = seed;
        this.style = style;
        this.partLabels = partLabels == null ? null : partLabels.clone();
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

    /** The true label of model part {@code part} (0-based). */
    int trueLabel(int part) {
        return partLabels == null ? part + 1 : partLabels[part];
    }
}
