package org.rigidparts.bench;

import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.rigidparts.Method;
import org.rigidparts.RigidParts;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;

/**
 * The thesis's own feature method as this code runs it (`--thesis true`:
 * its choices, every point, no refinement), for the comparison with the
 * thesis's 8.07 s per pair. Only the two real pairs: on all points of the
 * large generated ones its all-against-all matching would take minutes.
 */
@State(Scope.Benchmark)
public class ThesisBenchmark extends PairTiming {
    @Param({"ab3", "puppet"})
    public String workload;

    private PointSet[] poses;
    private final SegmentationOptions options = SegmentationOptions.defaults().thesisFeatureChoices().build();

    @Setup
    public void load() {
        poses = Workloads.load(workload);
    }

    @Benchmark
    public Segmentation segment() {
        return RigidParts.segment(poses[0], poses[1], Method.FEATURE, options);
    }
}
