package org.rigidparts.select;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.rigidparts.core.Deadline;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.eval.GroundTruth;
import org.rigidparts.generate.CaseGenerator;
import org.rigidparts.generate.GeneratedCase;
import org.rigidparts.generate.Splits;

/**
 * The true labelling of pair 151 of the test split (a body with six legs)
 * with a patch of the body's pose-1 outline, far from the legs, handed to
 * one leg: a stray piece that touches the body where the leg is not joined
 * to it, as an expansion, blind to the kinematic term, can leave one. In
 * pose 2 the leg is still one piece, so the leg pays no second part for it;
 * the broken joint and the patch's poor fit make it dear all the same. The
 * move hands the patch back to the body, and the energy falls.
 */
class HandbackMoveTest {
    private final GeneratedCase pair = CaseGenerator.generate(Splits.spec(Splits.Split.TEST, 151));

    @Test
    void aStrayPose1PieceGoesBackToTheBody() {
        PointSet in1 = pair.pose(1).points(), in2 = pair.pose(2).points();
        EnergyModel model = new EnergyModel(in1, in2, SegmentationOptions.defaults());
        GroundTruth truth = pair.truth();
        int n1 = model.pose1.size(), n2 = model.pose2.size();
        int[] labels = new int[n1 + n2];
        for (int k = 0; k < n1; k++) {
            labels[k] = truth.labels(1)[model.prep.inputIndex(1, k)];
        }
        for (int k = 0; k < n2; k++) {
            labels[n1 + k] = truth.labels(2)[model.prep.inputIndex(2, k)];
        }
        List<RigidTransform> motions = truth.motionsByLabel();
        int body = largest(labels, motions.size() + 1), leg = body == 1 ? 2 : 1;
        int[] stray = labels.clone();
        int patch = patch(stray, model.pose1, 0, body, leg, 2 * model.minPart1);

        MotionSelection s = model.selection(Deadline.NONE);
        for (RigidTransform t : motions) {
            double[] c = model.data.column(t);
            s.motions.add(t);
            s.columns.add(c);
            s.wholes.add(c);
        }
        s.labels = stray;
        s.restrict();
        assertEquals(2, model.pieces.pose1Pieces(stray, leg).length, "the patch is a second pose-1 piece of the leg");
        assertEquals(0, model.pieces.extraOf(stray, leg), "one piece in pose 2: no second part to pay");
        double before = s.restrictedEnergy(stray);

        assertTrue(HandbackMove.all(s));

        int back = 0;
        for (int i = 0; i < labels.length; i++) {
            back += labels[i] == body && stray[i] == leg && s.labels[i] == body ? 1 : 0;
        }
        assertTrue(back >= 0.9 * patch, back + " of " + patch + " patch points back");
        assertTrue(s.restrictedEnergy(s.labels) < before);
    }

    private static int largest(int[] labels, int count) {
        int[] size = new int[count];
        for (int f : labels) {
            size[f]++;
        }
        int best = 1;
        for (int f = 2; f < count; f++) {
            best = size[f] > size[best] ? f : best;
        }
        return best;
    }

    /** Hands the count body points nearest the body point farthest from the leg to the leg; returns the count. */
    private static int patch(int[] labels, PointSet pose, int offset, int body, int leg, int count) {
        double lx = 0, ly = 0;
        int legPoints = 0;
        for (int i = 0; i < pose.size(); i++) {
            if (labels[offset + i] == leg) {
                lx += pose.x(i);
                ly += pose.y(i);
                legPoints++;
            }
        }
        lx /= legPoints;
        ly /= legPoints;
        int far = -1;
        double farthest = -1;
        for (int i = 0; i < pose.size(); i++) {
            double d = Math.hypot(pose.x(i) - lx, pose.y(i) - ly);
            if (labels[offset + i] == body && d > farthest) {
                farthest = d;
                far = i;
            }
        }
        Integer[] byDistance = new Integer[pose.size()];
        for (int i = 0; i < byDistance.length; i++) {
            byDistance[i] = i;
        }
        final int centre = far;
        java.util.Arrays.sort(byDistance, (a, b) -> Double.compare(
                Math.hypot(pose.x(a) - pose.x(centre), pose.y(a) - pose.y(centre)),
                Math.hypot(pose.x(b) - pose.x(centre), pose.y(b) - pose.y(centre))));
        int handed = 0;
        for (int k = 0; k < byDistance.length && handed < count; k++) {
            int i = byDistance[k];
            if (labels[offset + i] == body) {
                labels[offset + i] = leg;
                handed++;
            }
        }
        return handed;
    }
}
