package org.rigidparts.feature;

import org.rigidparts.core.Neighbourhoods;
import org.rigidparts.core.InputException;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.core.StageTimer;

/** Normals and FPFH of one pose (thesis 4.1), computed once for the whole object. */
final class Descriptors {
    final Normals normals;
    final double[] histograms;
    final int bins;

    Descriptors(Normals normals, double[] histograms, int bins) {
        this.normals = normals;
        this.histograms = histograms;
        this.bins = bins;
    }

    /** A histogram needs neighbours; say so plainly instead of matching empty histograms. */
    private static void checkNeighbours(Neighbourhoods nb, int n, double radius) {
        int[] counts = new int[n];
        for (int i = 0; i < n; i++) {
            counts[i] = nb.count(i);
        }
        java.util.Arrays.sort(counts);
        int median = counts[n / 2];
        if (median < MIN_NEIGHBOURS) {
            throw new InputException(String.format(java.util.Locale.ROOT,
                    "Too few points for feature neighbourhoods: a point has a median of %d neighbours within "
                            + "%.1f px, at least %d are needed; the points are too sparse for the feature method.",
                    median, radius, MIN_NEIGHBOURS));
        }
    }

    /** Fewest neighbours a typical point needs for a meaningful histogram. */
    static final int MIN_NEIGHBOURS = 2;

    static Descriptors compute(PointSet p, SegmentationOptions o, double r, double scale, StageTimer timer,
            double progress) {
        timer.begin("Normals", progress);
        Neighbourhoods nn = Neighbourhoods.build(p, o.normalNeighbours(), o.normalSearchRadius(r, scale));
        Normals normals = Normals.estimate(p, nn);
        if (o.orientNormals()) {
            normals = normals.oriented(nn);
        }
        timer.begin("FPFH", progress + 0.05);
        Neighbourhoods fn = Neighbourhoods.build(p, o.featureNeighbours(), o.featureSearchRadius(r, scale));
        checkNeighbours(fn, p.size(), o.featureRadius(r, scale));
        HistogramLayout layout = HistogramLayout.valueOf(o.histogramLayout().toUpperCase(java.util.Locale.ROOT));
        int q = o.histogramBins();
        return new Descriptors(normals, Fpfh.compute(p, normals, o.orientNormals(), fn, layout, q), layout.bins(q));
    }
}
