package org.rigidparts.select;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.rigidparts.core.Deadline;
import org.rigidparts.core.IntList;
import org.rigidparts.core.RigidTransform;

/**
 * Multi-model fitting of rigid motions to the points of both poses, with one
 * energy: the data term of {@link MotionEnergy}, a Potts term on the
 * {@link NeighbourGraph}, a cost per motion in use and, when given, the
 * joint term of {@link Kinematics}. In the manner of
 * PEARL (Isack and Boykov, IJCV 2012) with label costs (Delong et al., IJCV
 * 2012): motions are chosen greedily from the proposals, then the energy is
 * lowered by moves: expansion moves on the labels, a refit of each motion to
 * its points, merges of two motions into one refitted to both (which is what
 * joins the fragments of one part along a straight edge, whose motions
 * differ by noise), splits of a label's pieces a limb apart into parts of
 * their own ({@link SplitMove}; each piece beyond a label's first pays the
 * label cost, see {@link Pieces}), handbacks of a label's smaller pieces to
 * other labels ({@link HandbackMove}), drops of motions that do not pay
 * their cost ({@link DropMove}), and the kinematic move; points that stay
 * unexplained ask the proposer, and {@link JointProposals}, for more. Since the restricted costs change with
 * the labels, a round can raise the energy: the lowest state seen at the end
 * of a round is the result. Label 0 is the outlier.
 */
final class MotionSelection {
    /** Rounds of expansion, refit, merge and drop at most. */
    static final int MAX_ROUNDS = 8;
    /** Expansion cycles per round at most. */
    static final int MAX_CYCLES = 3;
    /** Motions chosen at most, so that one pair cannot make the labelling slow. */
    static final int MAX_MOTIONS = 40;

    /** Where more proposals come from, for the nodes that no motion explains yet. */
    interface Proposer {
        List<RigidTransform> propose(boolean[] unexplained);
    }

    /** The outcome: per node a label (0 = outlier), and the motion of each label from 1. */
    static final class Result {
        final int[] labels;
        final RigidTransform[] motions;
        final double energy;
        final int rounds;

        Result(int[] labels, RigidTransform[] motions, double energy, int rounds) {
            this.labels = labels;
            this.motions = motions;
            this.energy = energy;
            this.rounds = rounds;
        }
    }

    final MotionEnergy data;
    final NeighbourGraph graph;
    /** Pairs of points within a limb's width: the parts they join are tried as one (see mergeBest). */
    final NeighbourGraph nearby;
    final double labelCost;
    final Pieces pieces;
    final int minNodes;
    final int minPart1;
    final int minPart2;
    final Deadline deadline;
    final List<RigidTransform> motions = new ArrayList<>();
    /** Per motion, each node's cost against the points its label holds (see restrict). */
    final List<double[]> columns = new ArrayList<>();
    /** Per motion, each node's cost against the whole hulls. */
    final List<double[]> wholes = new ArrayList<>();
    int[] labels;
    /** The motions the first greedy choice took, in order (see RestartedSelection). */
    final List<RigidTransform> picks = new ArrayList<>();

    /** The kinematic term, or null for none. */
    private final Kinematics kinematics;

    /**
     * @param labelCost what a motion in use costs, in the data term's units (squared sigmas)
     * @param minPart1 fewest pose-1 points of a part ({@code minPart2}: pose 2); fewer unexplained
     *        nodes than both together are not worth asking the proposer about
     */
    MotionSelection(MotionEnergy data, NeighbourGraph graph, NeighbourGraph nearby, double labelCost, int minPart1,
            int minPart2, Deadline deadline, Kinematics kinematics, Pieces pieces) {
        this.pieces = pieces;
        this.minPart1 = minPart1;
        this.minPart2 = minPart2;
        this.kinematics = kinematics;
        this.data = data;
        this.graph = graph;
        this.nearby = nearby;
        this.labelCost = labelCost;
        this.minNodes = minPart1 + minPart2;
        this.deadline = deadline;
    }

    Result run(List<RigidTransform> proposals, Proposer proposer) {
        int n = data.nodes();
        labels = new int[n];
        double[] current = new double[n];
        Arrays.fill(current, data.outlierCost());
        addGreedily(proposals, current);
        picks.addAll(motions);
        labels = cheapest();
        double energy = Double.POSITIVE_INFINITY;
        double bestEnergy = Double.POSITIVE_INFINITY;
        int[] bestLabels = null;
        List<RigidTransform> bestMotions = null;
        int round = 0;
        while (round < MAX_ROUNDS && !deadline.reached()) {
            round++;
            PottsLabelling l = labelling();
            l.expandAll(MAX_CYCLES, 1e-6, deadline);
            labels = l.label;
            restrict();
            l = labelling();
            l.expandAll(MAX_CYCLES, 1e-6, deadline);
            labels = l.label;
            refitAll();
            // past the time limit the round still cleans up (drops, merges check it themselves)
            boolean moved = kinematics != null && !deadline.reached() && KinematicMove.apply(this, kinematics);
            DropMove.unpaid(this);
            MergeMove.all(this);
            SplitMove.all(this);
            HandbackMove.all(this);
            DropMove.unpaid(this);
            compact();
            double now = energy();
            if (now < bestEnergy) {
                bestEnergy = now;
                bestLabels = labels.clone();
                bestMotions = new ArrayList<>(motions);
            }
            boolean asked = false;
            if (proposer != null && motions.size() < MAX_MOTIONS && !deadline.reached()) {
                boolean[] open = unexplained();
                if (count(open) >= minNodes) {
                    int before = motions.size();
                    List<RigidTransform> more = proposer.propose(open);
                    if (kinematics != null) {
                        more.addAll(JointProposals.propose(this, kinematics, open, minPart1));
                    }
                    addGreedily(more, dataCosts());
                    asked = motions.size() > before;
                }
            }
            if (!asked && !moved && energy - now < 1e-6 * Math.abs(now)) {
                energy = now;
                break;
            }
            energy = now;
        }
        if (bestLabels != null && energy() > bestEnergy) {
            labels = bestLabels;
            motions.clear();
            motions.addAll(bestMotions);
            columns.clear();
            wholes.clear();
            for (RigidTransform t : motions) {
                double[] c = data.column(t);
                columns.add(c);
                wholes.add(c);
            }
            restrict();
        }
        RigidTransform[] out = new RigidTransform[motions.size() + 1];
        out[0] = RigidTransform.IDENTITY;
        for (int k = 0; k < motions.size(); k++) {
            out[k + 1] = motions.get(k);
        }
        return new Result(labels.clone(), out, energy(), round);
    }

    /** The whole energy: data, Potts, the cost of each motion that labels a node and of each extra piece. */
    double energy() {
        return energy(labelling(), motions);
    }

    /** The whole energy of labelling l with these motions (motion k of label k + 1). */
    double energy(PottsLabelling l, List<RigidTransform> with) {
        boolean[] used = new boolean[with.size() + 1];
        for (int f : l.label) {
            used[f] = true;
        }
        int k = 0;
        for (int m = 1; m < used.length; m++) {
            k += used[m] ? 1 : 0;
        }
        return l.energy() + labelCost * (k + extraPieces(l.label, with.size() + 1))
                + (kinematics == null ? 0 : kinematics.energy(l.label, with));
    }

    /** Pieces beyond one per label, each paying as a part does. */
    int extraPieces(int[] with, int labelCount) {
        return pieces == null ? 0 : pieces.extra(with, labelCount);
    }

    /**
     * Adds proposals one at a time while the best one lowers the data cost by
     * more than it costs (facility location, greedy); {@code current} holds
     * each node's data cost so far and is updated.
     */
    private void addGreedily(List<RigidTransform> proposals, double[] current) {
        int n = current.length;
        List<double[]> cols = new ArrayList<>();
        for (RigidTransform t : proposals) {
            cols.add(data.column(t));
        }
        boolean[] taken = new boolean[cols.size()];
        while (motions.size() < MAX_MOTIONS) {
            int best = -1;
            double bestGain = labelCost;
            for (int p = 0; p < cols.size(); p++) {
                if (taken[p]) {
                    continue;
                }
                double[] c = cols.get(p);
                double gain = 0;
                for (int i = 0; i < n; i++) {
                    if (c[i] < current[i]) {
                        gain += current[i] - c[i];
                    }
                }
                if (gain > bestGain) {
                    bestGain = gain;
                    best = p;
                }
            }
            if (best < 0) {
                return;
            }
            taken[best] = true;
            double[] c = cols.get(best);
            for (int i = 0; i < n; i++) {
                current[i] = Math.min(current[i], c[i]);
            }
            motions.add(proposals.get(best));
            columns.add(c);
            wholes.add(c);
        }
    }

    /** Each node's cheapest label by its data cost alone. */
    private int[] cheapest() {
        int n = data.nodes();
        int[] out = new int[n];
        double[] best = new double[n];
        Arrays.fill(best, data.outlierCost());
        for (int k = 0; k < columns.size(); k++) {
            double[] c = columns.get(k);
            for (int i = 0; i < n; i++) {
                if (c[i] < best[i]) {
                    best[i] = c[i];
                    out[i] = k + 1;
                }
            }
        }
        return out;
    }

    private PottsLabelling labelling() {
        return labelling(columns);
    }

    PottsLabelling labelling(List<double[]> costs) {
        return labelling(costs, labels);
    }

    PottsLabelling labelling(List<double[]> costs, int[] start) {
        int n = data.nodes(), m = costs.size() + 1;
        double[] cost = new double[n * m];
        double outlier = data.outlierCost();
        for (int i = 0; i < n; i++) {
            cost[i * m] = outlier;
        }
        for (int k = 1; k < m; k++) {
            double[] c = costs.get(k - 1);
            for (int i = 0; i < n; i++) {
                cost[i * m + k] = c[i];
            }
        }
        return new PottsLabelling(graph, m, cost, start);
    }

    double[] dataCosts() {
        int n = data.nodes();
        double[] out = new double[n];
        for (int i = 0; i < n; i++) {
            out[i] = labels[i] == 0 ? data.outlierCost() : columns.get(labels[i] - 1)[i];
        }
        return out;
    }

    int[] membersOf(int k) {
        return IntList.indicesOf(labels, k);
    }

    /** The nodes labelled a or b, or unexplained (label 0), which either may claim. */
    static boolean[] held(int[] labels, int a, int b) {
        boolean[] out = new boolean[labels.length];
        for (int i = 0; i < labels.length; i++) {
            int f = labels[i];
            out[i] = f == 0 || f == a || f == b;
        }
        return out;
    }

    /**
     * Each motion's costs measured against the points its label holds in the
     * other pose (and the unexplained ones) instead of the whole hulls: a
     * motion then explains a point only if it carries it onto its own part,
     * which most chance alignments with another part's outline do not survive.
     */
    void restrict() {
        for (int k = 1; k <= motions.size(); k++) {
            columns.set(k - 1, data.column(motions.get(k - 1), data.heldBy(held(labels, k, k))));
        }
    }

    /** Refits each motion to its own nodes, kept where it lowers their data cost. */
    private void refitAll() {
        for (int k = 1; k <= motions.size(); k++) {
            int[] member = membersOf(k);
            if (member.length < 2) {
                continue;
            }
            MotionEnergy.Target target = data.heldBy(held(labels, k, k));
            RigidTransform t = data.refit(member, motions.get(k - 1), target);
            double[] c = data.column(t, target);
            // both against the points the label holds now, which the last expansion changed
            double[] was = data.column(motions.get(k - 1), target);
            if (sum(c, member) < sum(was, member)) {
                motions.set(k - 1, t);
                columns.set(k - 1, c);
                wholes.set(k - 1, data.column(t));
            } else {
                columns.set(k - 1, was);
            }
        }
    }

    /** The energy of a labelling with each motion's costs measured against the points it holds there. */
    double restrictedEnergy(int[] with) {
        return restrictedEnergy(with, motions, wholes);
    }

    /** The same for given motions and their whole-hull costs. */
    double restrictedEnergy(int[] with, List<RigidTransform> given, List<double[]> whole) {
        boolean[] used = new boolean[given.size() + 1];
        for (int f : with) {
            used[f] = true;
        }
        List<double[]> costs = new ArrayList<>();
        for (int k = 1; k <= given.size(); k++) {
            costs.add(used[k] ? data.column(given.get(k - 1), data.heldBy(held(with, k, k))) : whole.get(k - 1));
        }
        return energy(labelling(costs, with), given);
    }

    /**
     * The energy of a given labelling (label k + 1 moving by motion k, 0 the
     * outlier), each motion first refitted to its nodes as the method's
     * refits do, then priced as the method prices its own states: each
     * label's costs against the points it holds. This selection's own state
     * is left alone.
     */
    double energyOf(int[] with, List<RigidTransform> given) {
        List<RigidTransform> fitted = new ArrayList<>();
        List<double[]> costs = new ArrayList<>();
        for (int k = 1; k <= given.size(); k++) {
            int[] member = IntList.indicesOf(with, k);
            MotionEnergy.Target target = data.heldBy(held(with, k, k));
            RigidTransform t = given.get(k - 1);
            if (member.length >= 2) {
                RigidTransform refitted = data.refit(member, t, target);
                t = data.cost(refitted, member, target) < data.cost(t, member, target) ? refitted : t;
            }
            fitted.add(t);
            costs.add(data.column(t, target));
        }
        return energy(labelling(costs, with), fitted);
    }

    /** Removes motions that label no node, renumbering the rest in order. */
    private void compact() {
        int m = motions.size() + 1;
        int[] sizes = new int[m];
        for (int f : labels) {
            sizes[f]++;
        }
        int[] renumber = new int[m];
        List<RigidTransform> keptMotions = new ArrayList<>();
        List<double[]> keptColumns = new ArrayList<>(), keptWholes = new ArrayList<>();
        for (int k = 1; k < m; k++) {
            if (sizes[k] > 0) {
                keptMotions.add(motions.get(k - 1));
                keptColumns.add(columns.get(k - 1));
                keptWholes.add(wholes.get(k - 1));
                renumber[k] = keptMotions.size();
            }
        }
        motions.clear();
        motions.addAll(keptMotions);
        columns.clear();
        columns.addAll(keptColumns);
        wholes.clear();
        wholes.addAll(keptWholes);
        for (int i = 0; i < labels.length; i++) {
            labels[i] = renumber[labels[i]];
        }
    }

    /**
     * The nodes whose own label leaves them beyond 2 sigma (a cost of 4): a
     * right motion leaves a point there one time in twenty, while a limb
     * that a neighbour's motion half explains sits there along most of its
     * length. On the tune split, asking for proposals from 1, 2 and 3 sigma
     * on (a cost of 1, 4, 9) put 121, 129 and 119 of 312 pairs right.
     */
    private boolean[] unexplained() {
        double[] c = dataCosts();
        boolean[] out = new boolean[c.length];
        for (int i = 0; i < c.length; i++) {
            out[i] = c[i] >= OPEN_COST;
        }
        return out;
    }

    /** See {@link #unexplained()}. */
    static final double OPEN_COST = 4;

    private static int count(boolean[] b) {
        int c = 0;
        for (boolean x : b) {
            c += x ? 1 : 0;
        }
        return c;
    }

    static double sum(double[] values, int[] nodes) {
        double s = 0;
        for (int i : nodes) {
            s += values[i];
        }
        return s;
    }
}
