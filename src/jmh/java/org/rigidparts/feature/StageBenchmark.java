package org.rigidparts.feature;

import java.util.Random;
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
import org.rigidparts.core.GridIndex;
import org.rigidparts.core.Icp;
import org.rigidparts.core.IntList;
import org.rigidparts.core.Neighbourhoods;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.PreparedPair;
import org.rigidparts.core.ProgressListener;
import org.rigidparts.core.RegionGrowing;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.core.StageTimer;
import org.rigidparts.generate.LargeHull;

/**
 * The feature pipeline's stages one at a time, on a generated puppet pair of
 * {@code size} hull pixels per pose. Cleaning, thinning and region growing
 * see every point; the other stages run, as in the pipeline, on the thinned
 * working set (at most {@link SegmentationOptions#workingPoints()} points).
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(value = 1, jvmArgs = {"-Xmx2g"})
public class StageBenchmark {
    @Param({"1000", "10000", "100000", "200000"})
    public int size;

    private final SegmentationOptions options = SegmentationOptions.defaults();
    private LargeHull.Pose2D[] pair;
    private PreparedPair full;
    private PreparedPair work;
    private double r;
    private double scale;
    private Descriptors d1;
    private Descriptors d2;
    private Correspondences matches;
    private Subset src;
    private Subset dst;
    private PointSet w1;
    private PointSet w2;
    private int[] forearm1;
    private int[] upperArm1;
    private int[] rest2;
    private RigidTransform upperArmMotion;
    private double[] joint;

    @Setup
    public void prepare() {
        pair = LargeHull.puppetPair(size);
        full = PreparedPair.prepare(pair[0].points, pair[1].points, options);
        work = full.thinned(options.workingPoints());
        r = work.resolution();
        scale = work.scale();
        w1 = work.object(1);
        w2 = work.object(2);
        StageTimer timer = new StageTimer(ProgressListener.NONE);
        d1 = Descriptors.compute(w1, options, r, scale, timer, 0);
        d2 = Descriptors.compute(w2, options, r, scale, timer, 0);
        matches = match();
        src = new Subset(w1, IntList.range(w1.size()), options.growRadius(r));
        dst = new Subset(w2, IntList.range(w2.size()), options.growRadius(r));
        // the left forearm (part 4) hangs on the left upper arm (part 3)
        IntList fore = new IntList(), upper = new IntList(), rest = new IntList();
        for (int k = 0; k < w1.size(); k++) {
            int label = pair[0].labels[work.inputIndex(1, k)];
            if (label == 4) {
                fore.add(k);
            } else if (label == 3) {
                upper.add(k);
            }
        }
        for (int k = 0; k < w2.size(); k++) {
            int label = pair[1].labels[work.inputIndex(2, k)];
            if (label == 4 || label == 3) {
                rest.add(k);
            }
        }
        forearm1 = fore.toArray();
        upperArm1 = upper.toArray();
        rest2 = rest.toArray();
        upperArmMotion = pair[0].motionTo(pair[1], 2);
        joint = pair[0].joint(3);
    }

    private Correspondences match() {
        HistogramDistance distance = HistogramDistance.parse(options.histogramDistance());
        return FeatureMatcher.reciprocal(d1.histograms, IntList.range(w1.size()), d2.histograms,
                IntList.range(w2.size()), d1.bins, distance);
    }

    @Benchmark
    public PreparedPair cleaning() {
        return PreparedPair.prepare(pair[0].points, pair[1].points, options);
    }

    @Benchmark
    public PreparedPair thinning() {
        return full.thinned(options.workingPoints());
    }

    @Benchmark
    public RegionGrowing.Components regionGrowing() {
        PointSet p = full.object(1);
        double radius = options.growRadius(full.resolution());
        return RegionGrowing.grow(p, new GridIndex(p, radius), radius, null);
    }

    @Benchmark
    public Normals normals() {
        return Normals.estimate(w1, Neighbourhoods.build(w1, options.normalNeighbours(),
                options.normalSearchRadius(r, scale)));
    }

    @Benchmark
    public Descriptors normalsAndFpfh() {
        return Descriptors.compute(w1, options, r, scale, new StageTimer(ProgressListener.NONE), 0);
    }

    @Benchmark
    public Correspondences matching() {
        return match();
    }

    @Benchmark
    public LrpRansac.Result ransac() {
        LrpRansac ransac = new LrpRansac(options.ransacOverlap(r), options.growRadius(r), options.featureRadius(r, scale),
                options.ransacConfidence(), options.ransacMaxIterations(), r, options.minPartPoints(w1.size()),
                options.minPartPoints(w2.size()));
        return ransac.run(src, dst, matches, new Random(1));
    }

    @Benchmark
    public Icp.Result icp() {
        return new Icp(options.icpIterations()).register(w1, w2, RigidTransform.IDENTITY);
    }

    @Benchmark
    public LinkedPartSearch.Result jointRotation() {
        double feature = options.featureRadius(r, scale);
        Subset child = new Subset(w1, forearm1, options.growRadius(r));
        Subset target = new Subset(w2, rest2, options.growRadius(r));
        Subset parent = new Subset(w1, upperArm1, options.growRadius(r));
        return new LinkedPartSearch(options.jointOverlap(r), options.minJointWeight()).run(child, target, joint[0],
                joint[1], upperArmMotion, parent, 2 * feature, feature);
    }
}
