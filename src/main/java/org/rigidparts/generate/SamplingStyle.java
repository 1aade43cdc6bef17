package org.rigidparts.generate;

import java.util.Locale;
import java.util.Random;
import org.rigidparts.core.IntList;

/**
 * How a rendered hull is changed into what a user brings: points dropped at
 * random, a traced hull's points moved by a pixel (wobble) and
 * stretches of it left out (gaps), and lines drawn wider than a pixel. The
 * plain style changes nothing and draws no random number.
 */
public final class SamplingStyle {
    public static final SamplingStyle PLAIN = new SamplingStyle(1, false, 0, 1);
    /** The shortest and longest gap, in points: 15-60 px of a tracing with points 7-10 px apart. */
    static final int GAP_MIN = 2;
    static final int GAP_MAX = 6;

    /** Share of the points kept, 1 for all. */
    final double keep;
    final boolean wobble;
    /** Runs of 2-6 consecutive points of the list left out, as a tracing misses a stretch. */
    final int gaps;
    /** Line width, px. */
    final int lineWidth;

    public SamplingStyle(double keep, boolean wobble, int gaps, int lineWidth) {
        if (!(keep > 0 && keep <= 1) || gaps < 0 || lineWidth < 1) {
            throw new IllegalArgumentException("keep " + keep + ", gaps " + gaps + ", line width " + lineWidth);
        }
        this.keep = keep;
        this.wobble = wobble;
        this.gaps = gaps;
        this.lineWidth = lineWidth;
    }

    public boolean isPlain() {
        return keep == 1 && !wobble && gaps == 0 && lineWidth == 1;
    }

    /** A short label, e.g. "kept85" or "wobble-gaps2-3px". */
    public String label() {
        StringBuilder b = new StringBuilder();
        if (keep < 1) {
            b.append(String.format(Locale.ROOT, "-kept%.0f", 100 * keep));
        }
        if (wobble) {
            b.append("-wobble");
        }
        if (gaps > 0) {
            b.append("-gaps").append(gaps);
        }
        if (lineWidth > 1) {
            b.append('-').append(lineWidth).append("px");
        }
        return b.length() == 0 ? "plain" : b.substring(1);
    }

    /**
     * The changed pose: its points in their order (a traced hull's order
     * follows its contour, so a gap is a run of the list), each with its
     * true label; widened points keep their label, the lowest where two meet.
     */
    RenderedPose apply(RenderedPose p, Random rng) {
        if (isPlain()) {
            return p;
        }
        int n = p.size();
        boolean[] drop = new boolean[n];
        for (int g = 0; g < gaps && n > 0; g++) {
            int len = GAP_MIN + rng.nextInt(GAP_MAX - GAP_MIN + 1), at = rng.nextInt(n);
            for (int k = 0; k < len; k++) {
                drop[(at + k) % n] = true;
            }
        }
        IntList xy = new IntList(), labels = new IntList();
        for (int i = 0; i < n; i++) {
            if (drop[i] || (keep < 1 && rng.nextDouble() >= keep)) {
                continue;
            }
            int x = p.x(i) + (wobble ? rng.nextInt(3) - 1 : 0), y = p.y(i) + (wobble ? rng.nextInt(3) - 1 : 0);
            xy.add(Math.max(0, Math.min(p.width() - 1, x)));
            xy.add(Math.max(0, Math.min(p.height() - 1, y)));
            labels.add(p.truth(i));
        }
        return widened(p, xy.toArray(), labels.toArray());
    }

    private RenderedPose widened(RenderedPose p, int[] xy, int[] labels) {
        int w = p.width(), h = p.height(), lo = -(lineWidth - 1) / 2, hi = lineWidth / 2;
        long[] keys = new long[labels.length * lineWidth * lineWidth];
        int n = 0;
        for (int k = 0; k < labels.length; k++) {
            for (int dy = lo; dy <= hi; dy++) {
                for (int dx = lo; dx <= hi; dx++) {
                    int x = xy[2 * k] + dx, y = xy[2 * k + 1] + dy;
                    if (x >= 0 && y >= 0 && x < w && y < h) {
                        keys[n++] = ((long) y * w + x) << 16 | labels[k];
                    }
                }
            }
        }
        java.util.Arrays.sort(keys, 0, n);
        IntList px = new IntList(), py = new IntList(), truth = new IntList();
        long last = -1;
        for (int k = 0; k < n; k++) {
            long pixel = keys[k] >>> 16;
            if (pixel != last) {
                px.add((int) (pixel % w));
                py.add((int) (pixel / w));
                truth.add((int) (keys[k] & 0xffff));
                last = pixel;
            }
        }
        return new RenderedPose(w, h, px.toArray(), py.toArray(), truth.toArray(), p.joints(), null);
    }

    /**
     * A random style for the benchmark, by how the hull was sampled: a traced
     * hull wobbles half the time and has one or two gaps half the time; a
     * sparse one (every 3-6 px) loses up to a fifth of its points at random;
     * a quarter of the dense outlines, which are lines, are drawn 2-4 px wide.
     */
    static SamplingStyle draw(Random rng, Sampling sampling) {
        boolean traced = sampling == Sampling.TRACED, sparse = sampling == Sampling.SPARSE;
        double keep = sparse ? 0.8 + 0.2 * rng.nextDouble() : 1;
        boolean wobble = traced && rng.nextBoolean();
        int gaps = traced && rng.nextBoolean() ? 1 + rng.nextInt(2) : 0;
        int width = sampling == Sampling.DENSE && rng.nextDouble() < 0.25 ? 2 + rng.nextInt(3) : 1;
        return new SamplingStyle(keep, wobble, gaps, width);
    }
}
