package org.rigidparts.bench;

import java.io.File;
import org.rigidparts.core.PointSet;
import org.rigidparts.generate.LargeHull;
import org.rigidparts.imagej.ImagePoints;
import org.rigidparts.imagej.StackFiles;

/** The pose pairs the benchmarks run on. */
final class Workloads {
    private Workloads() {
    }

    /**
     * {@code ab3}: the thesis's ArticulatedBody3 (needs ../shared); {@code puppet}:
     * the bundled dense sample, about 2,000 points per pose; a number: a
     * generated puppet pair with about that many hull pixels per pose.
     */
    static PointSet[] load(String name) {
        if (name.equals("ab3")) {
            File f = new File(System.getProperty("rigidparts.shared", "../shared"),
                    "thesis-data/feature/ArticulatedBody3.tif");
            if (!f.isFile()) {
                throw new IllegalStateException("ArticulatedBody3.tif not found at " + f
                        + "; the ab3 workload needs ../shared/thesis-data");
            }
            return ImagePoints.fromStack(StackFiles.open(f));
        }
        if (name.equals("puppet")) {
            return ImagePoints.fromStack(StackFiles.open(new File("test-data/puppet-arms-dense.tif")));
        }
        LargeHull.Pose2D[] pair = LargeHull.puppetPair(Integer.parseInt(name));
        return new PointSet[] {pair[0].points, pair[1].points};
    }
}
