package org.rigidparts.bench;

import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.rigidparts.Method;
import org.rigidparts.RigidParts;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;
import org.rigidparts.core.SegmentationOptions;

/** Whole pipelines, one pose pair per call, warm JVM, one thread. */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.SampleTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(value = 1, jvmArgs = {"-Xmx2g"})
public class PipelineBenchmark {
    @Param({"ab3", "puppet", "1000", "10000", "100000", "200000"})
    public String workload;

    @Param({"feature", "linear"})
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
