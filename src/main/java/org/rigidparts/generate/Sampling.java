package org.rigidparts.generate;

/** How the hull of a rendered pose becomes points. */
public enum Sampling {
    /** Every boundary pixel of the silhouette. */
    DENSE,
    /** Points every 7 to 10 px along the hull, like the thesis's hand tracings (4.2.2). */
    TRACED;

    public static final double TRACED_MIN_STEP = 7.0;
    public static final double TRACED_MAX_STEP = 10.0;
}
