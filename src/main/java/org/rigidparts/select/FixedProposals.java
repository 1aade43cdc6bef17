package org.rigidparts.select;

import java.util.ArrayList;
import java.util.List;
import org.rigidparts.core.RigidTransform;

/**
 * A proposer with a fixed list of motions and nothing more to offer. Given
 * the true motions of a generated case, it measures what the energy and its
 * moves make of perfect proposals: the ceiling of the selection, apart from
 * the proposals' own misses (evaluate --proposals truth).
 */
public final class FixedProposals implements MotionProposer {
    private final List<RigidTransform> motions;

    public FixedProposals(List<RigidTransform> motions) {
        this.motions = new ArrayList<>(motions);
    }

    @Override
    public List<RigidTransform> initial() {
        return new ArrayList<>(motions);
    }

    @Override
    public List<RigidTransform> more(boolean[] unexplained1, boolean[] unexplained2) {
        return new ArrayList<>();
    }
}
