package org.rigidparts.generate;

/** How the hull of a rendered pose becomes points. */
public enum Sampling {
    /** Every boundary pixel of the silhouette. */
    DENSE(0, 0),
    /** Points every 7 to 10 px along the hull, like the thesis's hand tracings (4.2.2). */
    TRACED(7, 10),
    /** Points every 3 to 6 px along the hull, as an outline sampled more finely than by hand. */
    SPARSE(3, 6),
    /**
     * The silhouette itself, filled, with holes in some parts (Holes), as a
     * thresholded photo or a mask comes; its hull is what ImagePoints reads
     * back: the boundary, and parts thinner than HullPixels.WIDEST_LINE whole.
     */
    FILLED(0, 0);

    /** The kinds whose image is the hull itself, which the benchmark splits take in turn. */
    static final Sampling[] HULLS = {DENSE, TRACED, SPARSE};

    public static final double TRACED_MIN_STEP = 7.0;
    public static final double TRACED_MAX_STEP = 10.0;

    /** The shortest and longest step between points along the hull, px; 0 for every boundary pixel. */
    final double minStep;
    final double maxStep;

    Sampling(double minStep, double maxStep) {
        this.minStep = minStep;
        this.maxStep = maxStep;
    }
}
