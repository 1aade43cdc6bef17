package org.rigidparts.linear;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.ForkJoinTask;
import org.rigidparts.core.IntList;
import org.rigidparts.core.Icp;
import org.rigidparts.core.Joint;
import org.rigidparts.core.Part;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.PreparedPair;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.core.StageTimer;

/**
 * The linear approach of thesis chapter 3: subdivide both poses along their
 * secondary axes until the associated sub clusters match (Algorithm 3.2),
 * merge adjacent matching leaves into rigid parts (Algorithm 3.3), and place
 * joints between neighbouring parts (3.4).
 */
public final class LinearPipeline {
    public static final String NAME = "linear";

    private LinearPipeline() {
    }

    public static Segmentation run(PointSet pose1, PointSet pose2, SegmentationOptions options) {
        return run(pose1, pose2, options, ProgressListener.NONE);
    }

    /**
     * The linear method thins only poses this many times larger than the
     * feature method's working set: its matching threshold follows the
     * resolution closely, so it keeps the input's own sampling as long as
     * its cost allows (up to 3,000 points per pose by default).
     */
    static final int WORKING_FACTOR = 3;

    public static Segmentation run(PointSet pose1, PointSet pose2, SegmentationOptions options,
            ProgressListener progress) {
        return analyse(pose1, pose2, options, progress).segmentation();
    }

    /** The segmentation and the sub clusters (leaves of the cluster tree) it was merged from. */
    public static LinearResult analyse(PointSet pose1, PointSet pose2, SegmentationOptions options,
            ProgressListener progress) {
        StageTimer timer = new StageTimer(progress);
        timer.begin("Removing noise", 0.0);
        PreparedPair prepared = PreparedPair.prepare(pose1, pose2, options)
                .thinned(WORKING_FACTOR * options.workingPoints());
        return run(prepared, options, progress, timer);
    }

    /**
     * One pool per thread count, made on first use and kept: a pair takes a
     * few milliseconds, and starting threads for each would cost as much as
     * they save. The pool's threads are daemons and end when idle a while.
     */
    private static final ConcurrentHashMap<Integer, ForkJoinPool> POOLS = new ConcurrentHashMap<>();

    private static ForkJoinPool pool(int threads) {
        return POOLS.computeIfAbsent(threads, ForkJoinPool::new);
    }

    static LinearResult run(PreparedPair prepared, SegmentationOptions options, ProgressListener progress,
            StageTimer timer) {
        double r = prepared.resolution();
        PointSet o1 = prepared.object(1);
        PointSet o2 = prepared.object(2);
        // in the pool the tree subdivides large nodes side by side and registers both directions of
        // large pairs at once (see ClusterTree, ClusterMatcher); the results are the same
        ForkJoinPool pool = options.threads() > 1 ? pool(options.threads()) : null;
        Icp icp = new Icp(options.icpIterations(), options.matchTrim());
        ClusterMatcher matcher = new ClusterMatcher(o1, o2, icp, options.matchThreshold(r), pool != null);

        timer.begin("Cluster tree", 0.1);
        ClusterTree tree = new ClusterTree(o1, o2, matcher, options.maxTreeDepth(), progress, pool != null);
        ClusterPair root = new ClusterPair(IntList.range(o1.size()), IntList.range(o2.size()));
        List<ClusterPair> leaves = pool == null ? tree.leaves(root)
                : pool.invoke(ForkJoinTask.adapt(() -> tree.leaves(root)));
        timer.begin("Merging", 0.7);
        List<ClusterPair> merged = pool == null ? SubclusterMerger.merge(leaves, matcher)
                : pool.invoke(ForkJoinTask.adapt(() -> SubclusterMerger.merge(leaves, matcher)));

        int[] l1 = new int[o1.size()];
        int[] l2 = new int[o2.size()];
        List<Part> parts = new ArrayList<>();
        for (ClusterPair c : merged) {
            int id = parts.size() + 1;
            for (int i : c.pose1) {
                l1[i] = id;
            }
            for (int i : c.pose2) {
                l2[i] = id;
            }
            if (c.registration == null) {
                matcher.match(c);
            }
            parts.add(new Part(id, c.pose1.length, c.pose2.length, c.registration.transform(),
                    c.registration.symmetricError()));
        }

        timer.begin("Joints", 0.9);
        JointEstimator joints = new JointEstimator(options.jointNeighbours(), options.adjacencyRadius(r));
        RigidTransform[] motions = new RigidTransform[parts.size() + 1];
        for (Part p : parts) {
            motions[p.id()] = p.transform();
        }
        List<Joint> found = joints.estimate(o1, l1, o2, l2, parts.size(), motions);
        int[] leaf1 = new int[o1.size()], leaf2 = new int[o2.size()];
        for (int k = 0; k < leaves.size(); k++) {
            for (int i : leaves.get(k).pose1) {
                leaf1[i] = k + 1;
            }
            for (int i : leaves.get(k).pose2) {
                leaf2[i] = k + 1;
            }
        }
        int[] input1 = prepared.inputLabels(1, l1), input2 = prepared.inputLabels(2, l2);
        if (prepared.isThinned()) {
            parts = Part.recounted(parts, input1, input2);
        }
        timer.end();
        progress.progress("Done", 1.0);
        Segmentation s = new Segmentation(NAME, prepared.input(1), prepared.input(2), input1, input2, parts, found,
                prepared.inputResolution(), prepared.scale(), timer.millis());
        return new LinearResult(s, prepared.inputLabels(1, leaf1), prepared.inputLabels(2, leaf2));
    }
}
