package org.rigidparts.generate;

import java.util.ArrayList;
import java.util.List;

/**
 * The committed test cases of {@code test-data/}. Changing anything here
 * changes the files: remake them with {@code generate} and commit both.
 */
public final class Catalog {
    private Catalog() {
    }

    /**
     * A puppet pose. Joint angles in degrees, in the order head, upper arm L,
     * forearm L, upper arm R, forearm R, thigh L, shin L, thigh R, shin R; the
     * right side is mirrored, so a positive angle moves a limb outwards on both
     * sides.
     */
    static Pose puppet(double rootDeg, double tx, double ty, double... joints) {
        double[] j = new double[10];
        for (int k = 0; k < joints.length; k++) {
            boolean right = k == 3 || k == 4 || k == 7 || k == 8;
            boolean limb = k > 0;
            j[k + 1] = limb && right ? -joints[k] : joints[k];
        }
        return new Pose(tx, ty, -90 + rootDeg, j);
    }

    public static List<CaseSpec> testData() {
        List<CaseSpec> cases = new ArrayList<>();
        ArticulatedModel puppet = Models.puppet().scaled(1.2);
        Pose stand = puppet(0, 0, 0, 0, 5, 10, 5, 10, 3, -3, 3, -3);
        addBoth(cases, "puppet-near", "nearly equal poses: every joint moves 10-12 degrees", puppet, stand,
                puppet(0, 6, 4, 10, 16, 21, 16, 22, 14, -14, -8, 8), 0, 11);
        addBoth(cases, "puppet-arms", "arms raised and bent, legs slightly moved", puppet, stand,
                puppet(0, 0, 0, -12, 75, 50, 80, 45, 15, -15, 15, -15), 0, 12);
        addBoth(cases, "puppet-legs", "a walking step: thighs and knees bend, arms swing", puppet, stand,
                puppet(0, 10, 0, 12, 25, -5, 20, 35, 35, -50, -12, 40), 0, 13);
        addBoth(cases, "puppet-rotated", "the whole body turned by 35 degrees and moved, joints changed",
                puppet, stand, puppet(35, 60, 30, 15, 40, 40, 35, -20, 20, -20, 18, 15), 0, 14);
        addBoth(cases, "puppet-strong", "strong joint changes up to 95 degrees", puppet, stand,
                puppet(0, 0, 0, -25, 100, 90, 70, -80, 65, -85, 55, 80), 0, 15);
        addBoth(cases, "puppet-touch", "one forearm folded onto the torso in pose 2", puppet, stand,
                puppet(0, 0, 0, 10, 20, 25, 15, -130, 15, -15, 15, -15), 0, 16);
        addBoth(cases, "puppet-noise", "moderate changes with noise specks around the body", puppet, stand,
                puppet(-15, -20, 10, -15, 45, 35, 40, 35, 20, -25, 25, -20), 6, 17);
        ArticulatedModel chain2 = Models.chain(2).scaled(1.2);
        addBoth(cases, "chain2", "two ellipses, the second bent by 40 degrees", chain2,
                new Pose(0, 0, 10, 0, 0), new Pose(20, 10, 25, 0, 40), 0, 21);
        ArticulatedModel chain3 = Models.chain(3).scaled(1.2);
        addBoth(cases, "chain3", "three ellipses, both joints bent", chain3,
                new Pose(0, 0, 0, 0, 10, -10), new Pose(0, 0, 15, 0, 50, -45), 0, 22);
        ArticulatedModel lamp = Models.lamp().scaled(1.2);
        addBoth(cases, "lamp", "a desk lamp: base, two arms and a shade (not human)", lamp,
                new Pose(0, 0, 0, 0, 0, 0, 0), new Pose(30, 0, 0, 0, 25, -30, 35), 0, 23);
        return cases;
    }

    private static void addBoth(List<CaseSpec> cases, String name, String description, ArticulatedModel model,
            Pose p1, Pose p2, int specks, long seed) {
        cases.add(new CaseSpec(name + "-dense", description + "; every hull pixel", model, p1, p2, Sampling.DENSE,
                specks, seed));
        cases.add(new CaseSpec(name + "-traced", description + "; points every 7-10 px", model, p1, p2,
                Sampling.TRACED, specks, seed + 100));
    }
}
