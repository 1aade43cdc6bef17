package org.rigidparts.core;

/**
 * How sure a result is, measured the same way whatever method made it: the
 * share of each part's points (both poses) that its own motion carries onto
 * the other pose's hull, and how many sets of parts no joint links to the
 * rest. A point is explained when it lands within a few times the hulls'
 * roughness (the residual a perfect motion leaves; at least a pixel) of the
 * other pose's curve. Both methods of the thesis leave a wrong result here:
 * a part matched to the wrong limb explains few of its points, and a hull cut
 * into many small clusters (the linear method on a puppet) falls apart into
 * sets with no joint between them.
 */
public final class Confidence {
    /**
     * Multiple of the hulls' roughness within which a point counts as
     * explained; the feature method's residual threshold is the same.
     */
    public static final double ROUGHNESS_FACTOR = 4.0;

    private final double[] shareByPart;
    private final double explained;
    private final int unlinkedSets;

    private Confidence(double[] shareByPart, double explained, int unlinkedSets) {
        this.shareByPart = shareByPart;
        this.explained = explained;
        this.unlinkedSets = unlinkedSets;
    }

    static Confidence of(Segmentation s) {
        int maxId = 0;
        for (Part p : s.parts()) {
            maxId = Math.max(maxId, p.id());
        }
        double reach = CurveDistance.REACH_SPACINGS * Math.max(1, s.resolution());
        CurveDistance c1 = new CurveDistance(s.points(1), reach), c2 = new CurveDistance(s.points(2), reach);
        double tau = Math.max(1.0, ROUGHNESS_FACTOR * Math.max(c1.roughness(), c2.roughness()));
        RigidTransform[][] motion = new RigidTransform[3][maxId + 1];
        for (Part p : s.parts()) {
            motion[1][p.id()] = p.transform();
            motion[2][p.id()] = p.transform().inverse();
        }
        int[] good = new int[maxId + 1], all = new int[maxId + 1];
        int labelled = 0, explainedPoints = 0;
        for (int pose = 1; pose <= 2; pose++) {
            PointSet p = s.points(pose);
            CurveDistance other = pose == 1 ? c2 : c1;
            for (int i = 0; i < p.size(); i++) {
                int id = s.label(pose, i);
                RigidTransform t = id > 0 && id <= maxId ? motion[pose][id] : null;
                if (t == null) {
                    continue;
                }
                double x = t.applyX(p.x(i), p.y(i)), y = t.applyY(p.x(i), p.y(i));
                boolean ok = other.distanceAtMost(x, y, 2 * tau) <= tau;
                all[id]++;
                good[id] += ok ? 1 : 0;
                labelled++;
                explainedPoints += ok ? 1 : 0;
            }
        }
        double[] share = new double[maxId + 1];
        for (int id = 1; id <= maxId; id++) {
            share[id] = all[id] == 0 ? 0 : (double) good[id] / all[id];
        }
        int objectPoints = s.points(1).size() + s.points(2).size();
        return new Confidence(share, objectPoints == 0 ? 0 : (double) explainedPoints / objectPoints,
                jointSets(s, maxId) - 1);
    }

    /** Connected sets of parts, parts linked by a joint; 1 when there are none. */
    private static int jointSets(Segmentation s, int maxId) {
        int[] root = new int[maxId + 1];
        for (int i = 0; i <= maxId; i++) {
            root[i] = i;
        }
        int sets = s.parts().size();
        for (Joint j : s.joints()) {
            int a = find(root, j.partA()), b = find(root, j.partB());
            if (a != b) {
                root[a] = b;
                sets--;
            }
        }
        return Math.max(1, sets);
    }

    private static int find(int[] root, int i) {
        while (root[i] != i) {
            root[i] = root[root[i]];
            i = root[i];
        }
        return i;
    }

    /** Share of part {@code id}'s points its motion explains; 0 for an id the result does not have. */
    public double part(int id) {
        return id > 0 && id < shareByPart.length ? shareByPart[id] : 0;
    }

    /** Share of all points of both poses, unassigned ones included, that their part's motion explains. */
    public double explained() {
        return explained;
    }

    /** Sets of parts, beyond one, that no joint links to the others. */
    public int unlinkedSets() {
        return unlinkedSets;
    }
}
