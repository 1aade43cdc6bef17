package org.rigidparts.core;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The result of either pipeline: a part label for every input point of each
 * pose (0 = unassigned or noise, k = part k in both poses), the parts with
 * their motions, and the joints.
 */
public final class Segmentation {
    private final String method;
    private final PointSet pose1;
    private final PointSet pose2;
    private final int[] labels1;
    private final int[] labels2;
    private final List<Part> parts;
    private final List<Joint> joints;
    private final double resolution;
    private final double scale;
    private final Map<String, Double> stageMillis;
    private final double explained;
    private final int unlinkedSets;
    private final boolean stoppedAtTimeLimit;
    private final InputReading input;
    /** Measured when first asked for: most results are only written once. */
    private volatile Confidence confidence;

    /**
     * Below this share of explained points a segmentation is flagged as
     * unreliable, and so is one with parts that no joint links to the rest
     * (see {@link #unlinkedSets()}). On the generated benchmark
     * (docs/benchmarks.md) the two flag 19 results, 8 of them wrong; of
     * the 71 they pass, 67 are right.
     */
    public static final double RELIABLE_SHARE = 0.90;

    public Segmentation(String method, PointSet pose1, PointSet pose2, int[] labels1, int[] labels2,
            List<Part> parts, List<Joint> joints, double resolution) {
        this(method, pose1, pose2, labels1, labels2, parts, joints, resolution, Double.NaN,
                Collections.<String, Double>emptyMap());
    }

    /**
     * @param scale the object's radius of gyration, px (see {@link PreparedPair#scale()})
     * @param stageMillis wall time of each pipeline stage, in the order they ran
     */
    public Segmentation(String method, PointSet pose1, PointSet pose2, int[] labels1, int[] labels2,
            List<Part> parts, List<Joint> joints, double resolution, double scale, Map<String, Double> stageMillis) {
        this(method, pose1, pose2, labels1, labels2, parts, joints, resolution, scale, stageMillis, Double.NaN);
    }

    /**
     * @param explained share of the object points, both poses, that their own
     *        part's motion explains (see {@link #explained()}); NaN if not measured
     */
    public Segmentation(String method, PointSet pose1, PointSet pose2, int[] labels1, int[] labels2,
            List<Part> parts, List<Joint> joints, double resolution, double scale, Map<String, Double> stageMillis,
            double explained) {
        this(method, pose1, pose2, labels1, labels2, parts, joints, resolution, scale, stageMillis, explained, 0);
    }

    /**
     * @param unlinkedSets sets of parts, beyond one, whose motions share no
     *        joint with the rest where they touch (see {@link #unlinkedSets()})
     */
    public Segmentation(String method, PointSet pose1, PointSet pose2, int[] labels1, int[] labels2,
            List<Part> parts, List<Joint> joints, double resolution, double scale, Map<String, Double> stageMillis,
            double explained, int unlinkedSets) {
        if (labels1.length != pose1.size() || labels2.length != pose2.size()) {
            throw new IllegalArgumentException("one label per point is required");
        }
        this.method = method;
        this.pose1 = pose1;
        this.pose2 = pose2;
        this.labels1 = labels1.clone();
        this.labels2 = labels2.clone();
        this.parts = Collections.unmodifiableList(new java.util.ArrayList<>(parts));
        this.joints = Collections.unmodifiableList(new java.util.ArrayList<>(joints));
        this.resolution = resolution;
        this.scale = scale;
        this.stageMillis = Collections.unmodifiableMap(new LinkedHashMap<>(stageMillis));
        this.explained = explained;
        this.unlinkedSets = unlinkedSets;
        this.stoppedAtTimeLimit = false;
        this.input = InputReading.POINTS;
    }

    private Segmentation(Segmentation s, boolean stoppedAtTimeLimit, InputReading input) {
        this.method = s.method;
        this.pose1 = s.pose1;
        this.pose2 = s.pose2;
        this.labels1 = s.labels1;
        this.labels2 = s.labels2;
        this.parts = s.parts;
        this.joints = s.joints;
        this.resolution = s.resolution;
        this.scale = s.scale;
        this.stageMillis = s.stageMillis;
        this.explained = s.explained;
        this.unlinkedSets = s.unlinkedSets;
        this.stoppedAtTimeLimit = stoppedAtTimeLimit;
        this.input = input;
        // the same points, labels, parts and joints: what was measured of them still holds
        this.confidence = s.confidence;
    }

    /** This result, marked as what the search had when its time limit was reached. */
    public Segmentation stoppedAtTimeLimit(boolean stopped) {
        return stopped == stoppedAtTimeLimit ? this : new Segmentation(this, stopped, input);
    }

    /** This result, saying how its points were read from an image. */
    public Segmentation withInput(InputReading reading) {
        return new Segmentation(this, stoppedAtTimeLimit, reading);
    }

    /** How the points were read; {@link InputReading#POINTS} when they were given as points. */
    public InputReading input() {
        return input;
    }

    /**
     * Whether the search stopped at its time limit (see
     * SegmentationOptions#timeLimitSeconds) and left steps out: the result
     * is what it had found by then.
     */
    public boolean stoppedAtTimeLimit() {
        return stoppedAtTimeLimit;
    }

    /**
     * How many sets of parts, beyond one, no joint links to the others. The
     * feature method links two touching parts when their motions move some
     * point of their contact alike, to within the limbs' thickness; for the
     * other methods it is the sets of the joint graph (see Confidence).
     * Every part of an articulated object hangs on the rest, so a result with
     * unlinked parts has most likely matched some limb to the wrong one, or
     * cut the hull into pieces.
     */
    public int unlinkedSets() {
        return Double.isNaN(explained) ? confidence().unlinkedSets() : unlinkedSets;
    }

    /**
     * Share of the object points of both poses whose part's motion carries
     * them onto the other pose's hull within the residual threshold: the
     * method's own measure where it has one (the feature and energy
     * methods), else {@link Confidence}'s, which measures the same way.
     */
    public double explained() {
        return Double.isNaN(explained) ? confidence().explained() : explained;
    }

    /** Per-part shares of explained points, and the joint graph's sets, measured alike for every method. */
    public Confidence confidence() {
        Confidence c = confidence;
        if (c == null) {
            c = Confidence.of(this);
            confidence = c;
        }
        return c;
    }

    /**
     * ", explained 93.2%", ", explained 71.0%: unreliable, ..." or ", explained
     * 95.0%, 2 groups of parts without a joint to the rest: unreliable, ...",
     * with ", stopped at the time limit" where it did; for one-line summaries.
     */
    public String confidenceNote() {
        String stopped = stoppedAtTimeLimit ? ", " + TIME_LIMIT_NOTE : "";
        int sets = unlinkedSets();
        String unlinked = sets == 0 ? ""
                : sets == 1 ? ", 1 group of parts without a joint to the rest"
                        : ", " + sets + " groups of parts without a joint to the rest";
        return String.format(java.util.Locale.ROOT, ", explained %.1f%%%s%s%s", 100 * explained(), unlinked, stopped,
                reliable() ? "" : ": " + UNRELIABLE_NOTE);
    }

    /** How summaries, tables and files say that a search stopped at its time limit. */
    public static final String TIME_LIMIT_NOTE = "stopped at the time limit";
    /** How summaries, overlays and figures say that a result is not {@link #reliable()}. */
    public static final String UNRELIABLE_NOTE = "unreliable, check the result";

    /**
     * False when the explained share is below {@link #RELIABLE_SHARE}, or
     * when some parts are not linked to the rest by a joint.
     */
    public boolean reliable() {
        return explained() >= RELIABLE_SHARE && unlinkedSets() == 0;
    }

    /** Name of the pipeline that produced this result, e.g. "linear". */
    public String method() {
        return method;
    }

    /** The input points of pose 1 or 2. */
    public PointSet points(int pose) {
        return pose == 1 ? pose1 : pose2;
    }

    /** A copy of the labels of pose 1 or 2, one per input point. */
    public int[] labels(int pose) {
        return pose == 1 ? labels1.clone() : labels2.clone();
    }

    public int label(int pose, int point) {
        return pose == 1 ? labels1[point] : labels2[point];
    }

    public List<Part> parts() {
        return parts;
    }

    public List<Joint> joints() {
        return joints;
    }

    /** The estimated resolution (median nearest-neighbour distance) used to derive parameters. */
    public double resolution() {
        return resolution;
    }

    /** The object's radius of gyration used to derive feature radii, px; NaN if not recorded. */
    public double scale() {
        return scale;
    }

    /** Milliseconds per stage, in the order the stages ran. */
    public Map<String, Double> stageMillis() {
        return stageMillis;
    }

    public Part part(int id) {
        for (Part p : parts) {
            if (p.id() == id) {
                return p;
            }
        }
        return null;
    }
}
