package org.rigidparts.select;

import java.util.List;
import org.rigidparts.core.RigidTransform;

/**
 * A source of candidate rigid motions, pose 1 to pose 2, for the energy to
 * choose from. Proposals are meant to be cheap and many: which of them
 * exist in the result, and which point follows which, is the energy's call.
 */
public interface MotionProposer {
    /** The first proposals, for the whole object. */
    List<RigidTransform> initial();

    /**
     * More proposals for the points no chosen motion explains yet, flagged
     * per point of pose 1 and of pose 2; empty when there are none to make.
     */
    List<RigidTransform> more(boolean[] unexplained1, boolean[] unexplained2);
}
