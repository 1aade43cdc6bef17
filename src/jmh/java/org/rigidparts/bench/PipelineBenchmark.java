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

/** Whole pipelines, one pose pair per call, warm JVM, one thread (timed as PairTiming says). */
@State(Scope.Benchmark)
public class PipelineBenchmark extends PairTiming {
    @Param({"ab3", "puppet", "1000", "10000", "100000", "200000"})
    public String workload;

    @Param({"feature", "energy", "linear"})
    public String method;

    private PointSet[] poses;
    private Method m;
    private final SegmentationOptions options = SegmentationOptions.defaults();

    @Setup
    public void load() {
        poses = Workloads.load(workload);
        m = Method.parse(method);
    }

    @Benchmark
    public Segmentation segment() {
        return RigidParts.segment(poses[0], poses[1], m, options);
    }
}
