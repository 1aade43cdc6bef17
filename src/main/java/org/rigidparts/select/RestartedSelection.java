package org.rigidparts.select;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.StageTimer;

/**
 * The selection run from several starts, the state of lowest energy kept.
 * The greedy first choice decides much of where the moves end. On a tool
 * whose two blades look alike it takes the two motions that swap the
 * blades; from there no expansion, merge or drop reaches the true pair,
 * though the true labelling costs a third less (tune-014: 1,303 against
 * 2,023, at half the label cost). So the search runs again with each of the
 * first choice's earliest picks barred from the proposals, one at a time,
 * and every end state is priced by the same energy.
 */
final class RestartedSelection {
    /**
     * Picks barred in turn, at most. On the tune split, barring the first 3
     * or 8 put 148 and 149 of 312 pairs right (142 with none), at 2.75 and
     * 4.3 times the split's whole time: the cheaper stays.
     */
    static final int BARRED_PICKS = 3;

    private RestartedSelection() {
    }

    /** The best of the starts, by {@link MotionSelection#energyOf}; reports progress from 0.5 to 0.95. */
    static MotionSelection.Result run(EnergyModel model, StageTimer timer, List<RigidTransform> proposals,
            MotionSelection.Proposer more) {
        timer.begin("Choosing motions", 0.5);
        MotionSelection first = model.selection(timer.deadline());
        MotionSelection.Result best = first.run(proposals, more);
        double lowest = first.energyOf(best.labels, motionsOf(best));
        List<RigidTransform> picks = first.picks;
        int starts = Math.min(BARRED_PICKS, picks.size());
        for (int j = 0; j < starts && !timer.deadline().reached(); j++) {
            timer.begin("Choosing motions", 0.5 + 0.45 * (j + 1) / (starts + 1));
            List<RigidTransform> pool = new ArrayList<>(proposals.size());
            for (RigidTransform t : proposals) {
                if (t != picks.get(j)) {
                    pool.add(t);
                }
            }
            MotionSelection again = model.selection(timer.deadline());
            MotionSelection.Result res = again.run(pool, more);
            double energy = again.energyOf(res.labels, motionsOf(res));
            if (energy < lowest) {
                lowest = energy;
                best = res;
            }
        }
        return best;
    }

    private static List<RigidTransform> motionsOf(MotionSelection.Result res) {
        return Arrays.asList(res.motions).subList(1, res.motions.length);
    }
}
