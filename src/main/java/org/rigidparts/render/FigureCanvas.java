package org.rigidparts.render;

/**
 * What a result's figure is drawn on: the few primitives it needs, so that
 * one drawing ({@link Figure}) makes both the PNG and the SVG. Coordinates and
 * sizes are in figure pixels; colours are 0xRRGGBB.
 */
interface FigureCanvas {
    void fillRect(double x, double y, double w, double h, int rgb);

    void fillCircle(double cx, double cy, double diameter, int rgb);

    /** A rectangle's outline, dashed with dashes and gaps four line widths long. */
    void dashedRect(double x, double y, double w, double h, double lineWidth, int rgb);

    /** A joint's ring: a black circle with a thinner white one on top, so that it shows on any colour. */
    void ring(double cx, double cy, double radius, double outerWidth, double innerWidth);

    /**
     * Text of {@code size} px, with a thin white halo so that it reads over
     * hull lines; centred on (x, y) when {@code centred}, else starting at x
     * on the baseline y.
     */
    void text(String text, double x, double y, double size, boolean bold, int rgb, boolean centred);
}
