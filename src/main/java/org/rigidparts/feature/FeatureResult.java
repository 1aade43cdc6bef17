package org.rigidparts.feature;

import org.rigidparts.core.InputReading;
import org.rigidparts.core.PreparedPair;
import org.rigidparts.core.Segmentation;

/** A feature-pipeline run: the shared result, the cleaned input, and the diagnostics. */
public final class FeatureResult {
    private final Segmentation segmentation;
    private final PreparedPair prepared;
    private final FeatureDiagnostics diagnostics;

    FeatureResult(Segmentation segmentation, PreparedPair prepared, FeatureDiagnostics diagnostics) {
        this.segmentation = segmentation;
        this.prepared = prepared;
        this.diagnostics = diagnostics;
    }

    public Segmentation segmentation() {
        return segmentation;
    }

    /** This run, its result saying how the points were read from an image. */
    public FeatureResult withInput(InputReading input) {
        return new FeatureResult(segmentation.withInput(input), prepared, diagnostics);
    }

    /** The cleaned poses; diagnostics index their object points. */
    public PreparedPair prepared() {
        return prepared;
    }

    public FeatureDiagnostics diagnostics() {
        return diagnostics;
    }
}
