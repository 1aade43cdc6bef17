package org.rigidparts.render;

/**
 * Perceptual colour distance: sRGB (D65) to CIELAB, and the CIEDE2000
 * difference of two Lab colours (Sharma, Wu and Dalal, Color Research and
 * Application 30, 2005), in which 1 is about the smallest difference an
 * observer sees side by side.
 */
public final class Cielab {
    private Cielab() {
    }

    /** {L, a, b} of an 0xRRGGBB colour. */
    public static double[] lab(int rgb) {
        double r = linear((rgb >> 16) & 0xff), g = linear((rgb >> 8) & 0xff), b = linear(rgb & 0xff);
        // sRGB primaries to XYZ, relative to the D65 white
        double x = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047;
        double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
        double z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883;
        double fx = f(x), fy = f(y), fz = f(z);
        return new double[] {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
    }

    private static double linear(int channel) {
        double c = channel / 255.0;
        return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
    }

    private static double f(double t) {
        return t > 216.0 / 24389 ? Math.cbrt(t) : (24389.0 / 27 * t + 16) / 116;
    }

    /** CIEDE2000 difference of two 0xRRGGBB colours. */
    public static double distance(int rgb1, int rgb2) {
        return deltaE2000(lab(rgb1), lab(rgb2));
    }

    /** CIEDE2000 difference of two {L, a, b} colours, with kL = kC = kH = 1. */
    public static double deltaE2000(double[] p, double[] q) {
        double c1 = Math.hypot(p[1], p[2]), c2 = Math.hypot(q[1], q[2]);
        double cMean7 = Math.pow((c1 + c2) / 2, 7);
        double g = 0.5 * (1 - Math.sqrt(cMean7 / (cMean7 + Math.pow(25, 7))));
        double a1 = (1 + g) * p[1], a2 = (1 + g) * q[1];
        double cp1 = Math.hypot(a1, p[2]), cp2 = Math.hypot(a2, q[2]);
        double h1 = hue(a1, p[2]), h2 = hue(a2, q[2]);
        double dL = q[0] - p[0], dC = cp2 - cp1;
        double dh = 0;
        if (cp1 * cp2 != 0) {
            dh = h2 - h1;
            if (dh > 180) {
                dh -= 360;
            } else if (dh < -180) {
                dh += 360;
            }
        }
        double dH = 2 * Math.sqrt(cp1 * cp2) * Math.sin(Math.toRadians(dh / 2));
        double lMean = (p[0] + q[0]) / 2, cMean = (cp1 + cp2) / 2;
        double hMean = h1 + h2;
        if (cp1 * cp2 != 0) {
            hMean = Math.abs(h1 - h2) <= 180 ? hMean / 2 : hMean < 360 ? (hMean + 360) / 2 : (hMean - 360) / 2;
        }
        double t = 1 - 0.17 * Math.cos(Math.toRadians(hMean - 30)) + 0.24 * Math.cos(Math.toRadians(2 * hMean))
                + 0.32 * Math.cos(Math.toRadians(3 * hMean + 6)) - 0.20 * Math.cos(Math.toRadians(4 * hMean - 63));
        double l50 = (lMean - 50) * (lMean - 50);
        double sL = 1 + 0.015 * l50 / Math.sqrt(20 + l50), sC = 1 + 0.045 * cMean, sH = 1 + 0.015 * cMean * t;
        double cMeanPow7 = Math.pow(cMean, 7);
        double rC = 2 * Math.sqrt(cMeanPow7 / (cMeanPow7 + Math.pow(25, 7)));
        double dTheta = 30 * Math.exp(-Math.pow((hMean - 275) / 25, 2));
        double rT = -Math.sin(Math.toRadians(2 * dTheta)) * rC;
        double l = dL / sL, c = dC / sC, h = dH / sH;
        return Math.sqrt(l * l + c * c + h * h + rT * c * h);
    }

    private static double hue(double a, double b) {
        if (a == 0 && b == 0) {
            return 0;
        }
        double h = Math.toDegrees(Math.atan2(b, a));
        return h < 0 ? h + 360 : h;
    }
}
