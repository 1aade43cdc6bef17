package org.rigidparts.render;

import java.util.Locale;

/**
 * A figure written as SVG 1.1 text, for papers: vectors that scale without
 * blur and that an editor can restyle. Consecutive dots of one colour (a
 * part's points) share one path element, which keeps a dense hull's file
 * small.
 */
final class SvgCanvas implements FigureCanvas {
    private final StringBuilder out = new StringBuilder(1 << 16);
    private final StringBuilder path = new StringBuilder();
    private int pathColour = -1;

    SvgCanvas(int width, int height) {
        out.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n")
                .append("<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"").append(width)
                .append("\" height=\"").append(height).append("\" viewBox=\"0 0 ").append(width).append(' ')
                .append(height).append("\" font-family=\"sans-serif\">\n")
                .append("<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n");
    }

    /** The document; the canvas is not drawn on after this. */
    String finish() {
        flush();
        return out.append("</svg>\n").toString();
    }

    @Override
    public void fillRect(double x, double y, double w, double h, int rgb) {
        into(rgb);
        path.append('M').append(num(x)).append(' ').append(num(y)).append('h').append(num(w)).append('v')
                .append(num(h)).append('h').append(num(-w)).append('z');
    }

    @Override
    public void fillCircle(double cx, double cy, double diameter, int rgb) {
        into(rgb);
        String r = num(diameter / 2);
        // two half-circle arcs: a whole circle inside one path
        path.append('M').append(num(cx - diameter / 2)).append(' ').append(num(cy)).append('a').append(r)
                .append(' ').append(r).append(" 0 1 0 ").append(num(diameter)).append(" 0a").append(r).append(' ')
                .append(r).append(" 0 1 0 ").append(num(-diameter)).append(" 0z");
    }

    @Override
    public void dashedRect(double x, double y, double w, double h, double lineWidth, int rgb) {
        flush();
        out.append("<rect x=\"").append(num(x)).append("\" y=\"").append(num(y)).append("\" width=\"")
                .append(num(w)).append("\" height=\"").append(num(h)).append("\" fill=\"none\" stroke=\"")
                .append(hex(rgb)).append("\" stroke-width=\"").append(num(lineWidth))
                .append("\" stroke-dasharray=\"").append(num(4 * lineWidth)).append("\"/>\n");
    }

    @Override
    public void ring(double cx, double cy, double radius, double outerWidth, double innerWidth) {
        flush();
        for (int k = 0; k < 2; k++) {
            out.append("<circle cx=\"").append(num(cx)).append("\" cy=\"").append(num(cy)).append("\" r=\"")
                    .append(num(radius)).append("\" fill=\"none\" stroke=\"").append(k == 0 ? "#000000" : "#ffffff")
                    .append("\" stroke-width=\"").append(num(k == 0 ? outerWidth : innerWidth)).append("\"/>\n");
        }
    }

    @Override
    public void text(String text, double x, double y, double size, boolean bold, int rgb, boolean centred) {
        flush();
        out.append("<text x=\"").append(num(x)).append("\" y=\"").append(num(y)).append("\" font-size=\"")
                .append(num(size)).append('"');
        if (bold) {
            out.append(" font-weight=\"bold\"");
        }
        if (centred) {
            out.append(" text-anchor=\"middle\" dy=\"0.35em\"");
        }
        out.append(" fill=\"").append(hex(rgb)).append("\" stroke=\"#ffffff\" stroke-width=\"2\"")
                .append(" paint-order=\"stroke\">").append(escape(text)).append("</text>\n");
    }

    private void into(int rgb) {
        if (rgb != pathColour) {
            flush();
            pathColour = rgb;
        }
    }

    private void flush() {
        if (path.length() > 0) {
            out.append("<path fill=\"").append(hex(pathColour)).append("\" d=\"").append(path).append("\"/>\n");
            path.setLength(0);
        }
        pathColour = -1;
    }

    private static String hex(int rgb) {
        return String.format(Locale.ROOT, "#%06x", rgb & 0xFFFFFF);
    }

    /** At most two decimals, without trailing zeros: figure pixels need no more. */
    static String num(double v) {
        long hundredths = Math.round(v * 100);
        if (hundredths % 100 == 0) {
            return Long.toString(hundredths / 100);
        }
        String s = String.format(Locale.ROOT, "%.2f", hundredths / 100.0);
        return s.endsWith("0") ? s.substring(0, s.length() - 1) : s;
    }

    static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("\"", "&quot;");
    }
}
