package org.rigidparts.eval;

/** How well a segmentation agrees with the ground truth of one case. */
public final class Score {
    private final String name;
    private final double accuracy;
    private final double accuracyAll;
    private final double adjustedRand;
    private final int predictedParts;
    private final int trueParts;
    private final double jointError;
    private final int scoredPoints;
    private final int excludedPoints;
    private final double resolution;
    private final double explained;
    private final int unlinkedSets;
    private final boolean stoppedAtTimeLimit;
    /** The energy method's energy of its answer and of the truth (EnergyAudit); NaN when not priced. */
    private final double energy;
    private final double truthEnergy;
    /** Wall time of the segmentation, ms; NaN when not timed. */
    private final double millis;

    Score(String name, double accuracy, double accuracyAll, double adjustedRand, int predictedParts, int trueParts,
            double jointError, int scoredPoints, int excludedPoints, double resolution, double explained) {
        this(name, accuracy, accuracyAll, adjustedRand, predictedParts, trueParts, jointError, scoredPoints,
                excludedPoints, resolution, explained, 0, false, Double.NaN, Double.NaN, Double.NaN);
    }

    private Score(String name, double accuracy, double accuracyAll, double adjustedRand, int predictedParts,
            int trueParts, double jointError, int scoredPoints, int excludedPoints, double resolution,
            double explained, int unlinkedSets, boolean stoppedAtTimeLimit, double energy, double truthEnergy,
            double millis) {
        this.millis = millis;
        this.energy = energy;
        this.truthEnergy = truthEnergy;
        this.accuracyAll = accuracyAll;
        this.unlinkedSets = unlinkedSets;
        this.stoppedAtTimeLimit = stoppedAtTimeLimit;
        this.resolution = resolution;
        this.explained = explained;
        this.name = name;
        this.accuracy = accuracy;
        this.adjustedRand = adjustedRand;
        this.predictedParts = predictedParts;
        this.trueParts = trueParts;
        this.jointError = jointError;
        this.scoredPoints = scoredPoints;
        this.excludedPoints = excludedPoints;
    }

    public String name() {
        return name;
    }

    /** The point spacing of the case, px. */
    public double resolution() {
        return resolution;
    }

    /** The median joint error in point spacings. */
    public double jointErrorInSpacings() {
        return jointError / resolution;
    }

    /** The segmentation's own explained share (see Segmentation#explained), NaN if not measured. */
    public double explained() {
        return explained;
    }

    /** The segmentation's sets of parts no joint links (see Segmentation#unlinkedSets). */
    public int unlinkedSets() {
        return unlinkedSets;
    }

    /** Whether the segmentation stopped at its time limit (see Segmentation#stoppedAtTimeLimit). */
    public boolean stoppedAtTimeLimit() {
        return stoppedAtTimeLimit;
    }

    /**
     * The same score, of a segmentation with this many sets of parts no joint
     * links, stopped at its time limit or not.
     */
    Score withOwnFlags(int sets, boolean stopped) {
        return new Score(name, accuracy, accuracyAll, adjustedRand, predictedParts, trueParts, jointError,
                scoredPoints, excludedPoints, resolution, explained, sets, stopped, energy, truthEnergy, millis);
    }

    /** The same score with the energy of the answer and of the truth. */
    public Score withEnergies(double answer, double truth) {
        return new Score(name, accuracy, accuracyAll, adjustedRand, predictedParts, trueParts, jointError,
                scoredPoints, excludedPoints, resolution, explained, unlinkedSets, stoppedAtTimeLimit, answer, truth,
                millis);
    }

    /** The same score of a segmentation that took this long, ms. */
    public Score withMillis(double ms) {
        return new Score(name, accuracy, accuracyAll, adjustedRand, predictedParts, trueParts, jointError,
                scoredPoints, excludedPoints, resolution, explained, unlinkedSets, stoppedAtTimeLimit, energy,
                truthEnergy, ms);
    }

    /** Wall time of the segmentation, ms, from its call to its result; NaN when not timed. */
    public double millis() {
        return millis;
    }

    /** The energy method's energy of its answer (see EnergyAudit); NaN when not priced. */
    public double energy() {
        return energy;
    }

    /** The energy of the true labelling, priced as the answer is; NaN when not priced. */
    public double truthEnergy() {
        return truthEnergy;
    }

    /**
     * Whether the segmentation passed its own confidence checks (see
     * Segmentation#reliable); true when it did not measure them.
     */
    public boolean reliable() {
        return Double.isNaN(explained)
                || (explained >= org.rigidparts.core.Segmentation.RELIABLE_SHARE && unlinkedSets == 0);
    }

    /**
     * Share of scored points whose part is right after the best one-to-one
     * matching of parts; the points near a true joint are not scored (see
     * Evaluator).
     */
    public double accuracy() {
        return accuracy;
    }

    /** The same share over every point of the object, those near a joint too. */
    public double accuracyAll() {
        return accuracyAll;
    }

    public double adjustedRand() {
        return adjustedRand;
    }

    public int predictedParts() {
        return predictedParts;
    }

    public int trueParts() {
        return trueParts;
    }

    /** Median distance, px, from each true joint to the nearest predicted joint; NaN without predictions. */
    public double jointError() {
        return jointError;
    }

    public int scoredPoints() {
        return scoredPoints;
    }

    /** Points left out because they lie in the band around a true joint. */
    public int excludedPoints() {
        return excludedPoints;
    }

    /** Right part count and at least the given accuracy. */
    public boolean isCorrect(double minAccuracy) {
        return predictedParts == trueParts && accuracy >= minAccuracy;
    }
}
