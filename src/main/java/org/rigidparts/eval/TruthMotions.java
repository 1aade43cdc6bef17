package org.rigidparts.eval;

import org.rigidparts.core.Icp;
import org.rigidparts.core.IntList;
import org.rigidparts.core.Moments;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;

/**
 * The true motion of every true part, fitted by ICP between the part's points
 * in the two poses (both principal-axis directions tried). Used to judge
 * whether a feature correspondence is right.
 */
public final class TruthMotions {
    private final RigidTransform[] motion;

    private TruthMotions(RigidTransform[] motion) {
        this.motion = motion;
    }

    /**
     * @param labels1 true label of each point of {@code pose1}
     */
    public static TruthMotions fit(PointSet pose1, int[] labels1, PointSet pose2, int[] labels2) {
        int max = 0;
        for (int l : labels1) {
            max = Math.max(max, l);
        }
        RigidTransform[] m = new RigidTransform[max + 1];
        Icp icp = new Icp(50, 0.1);
        for (int part = 1; part <= max; part++) {
            int[] a = IntList.indicesOf(labels1, part), b = IntList.indicesOf(labels2, part);
            if (a.length < 3 || b.length < 3) {
                continue;
            }
            PointSet p = pose1.subset(a), q = pose2.subset(b);
            Moments mp = Moments.of(p), mq = Moments.of(q);
            Icp.Result best = null;
            for (int flip = 0; flip < 2; flip++) {
                double angle = mq.orientation() - mp.orientation() + flip * Math.PI;
                RigidTransform rot = RigidTransform.rotationAbout(angle, mp.centroidX(), mp.centroidY());
                RigidTransform init = new RigidTransform(angle, rot.tx() + mq.centroidX() - mp.centroidX(),
                        rot.ty() + mq.centroidY() - mp.centroidY());
                Icp.Result r = icp.register(p, q, init);
                if (best == null || r.symmetricError() < best.symmetricError()) {
                    best = r;
                }
            }
            m[part] = best.transform();
        }
        return new TruthMotions(m);
    }


    /** The motion of true part {@code label}, or null. */
    public RigidTransform of(int label) {
        return label > 0 && label < motion.length ? motion[label] : null;
    }
}
