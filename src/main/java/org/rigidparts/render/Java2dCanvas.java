package org.rigidparts.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;

/** A figure drawn with Java 2D into an image, headless and without ImageJ. */
final class Java2dCanvas implements FigureCanvas {
    private final BufferedImage image;
    private final Graphics2D g;

    Java2dCanvas(int width, int height) {
        image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        g = image.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, width, height);
    }

    /** The finished image; the canvas is not drawn on after this. */
    BufferedImage finish() {
        g.dispose();
        return image;
    }

    @Override
    public void fillRect(double x, double y, double w, double h, int rgb) {
        g.setColor(new Color(rgb));
        g.fill(new Rectangle2D.Double(x, y, w, h));
    }

    @Override
    public void fillCircle(double cx, double cy, double diameter, int rgb) {
        g.setColor(new Color(rgb));
        g.fill(new Ellipse2D.Double(cx - diameter / 2, cy - diameter / 2, diameter, diameter));
    }

    @Override
    public void dashedRect(double x, double y, double w, double h, double lineWidth, int rgb) {
        float lw = (float) lineWidth;
        g.setStroke(new BasicStroke(lw, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10,
                new float[] {4 * lw, 4 * lw}, 0));
        g.setColor(new Color(rgb));
        g.draw(new Rectangle2D.Double(x, y, w, h));
    }

    @Override
    public void ring(double cx, double cy, double radius, double outerWidth, double innerWidth) {
        Ellipse2D.Double c = new Ellipse2D.Double(cx - radius, cy - radius, 2 * radius, 2 * radius);
        g.setStroke(new BasicStroke((float) outerWidth));
        g.setColor(Color.BLACK);
        g.draw(c);
        g.setStroke(new BasicStroke((float) innerWidth));
        g.setColor(Color.WHITE);
        g.draw(c);
    }

    @Override
    public void text(String text, double x, double y, double size, boolean bold, int rgb, boolean centred) {
        g.setFont(new Font(Font.SANS_SERIF, bold ? Font.BOLD : Font.PLAIN, (int) Math.round(size)));
        FontMetrics m = g.getFontMetrics();
        float tx = (float) (centred ? x - m.stringWidth(text) / 2.0 : x);
        float ty = (float) (centred ? y + (m.getAscent() - m.getDescent()) / 2.0 : y);
        g.setColor(Color.WHITE);
        for (int d = 0; d < 4; d++) {
            g.drawString(text, tx + (d < 2 ? -1 : 1), ty + (d % 2 == 0 ? -1 : 1));
        }
        g.setColor(new Color(rgb));
        g.drawString(text, tx, ty);
    }
}
