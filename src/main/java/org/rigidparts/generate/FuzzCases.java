package org.rigidparts.generate;

import java.util.Arrays;
import java.util.Locale;
import java.util.Random;
import org.rigidparts.core.IntList;

/**
 * The stacks of the fuzz campaign, each drawn from a seed and its index
 * alone: about half are random articulated objects (RandomModels), the rest
 * hostile (see FuzzCase.Kind). Every stack also draws its canvas (12 to
 * 9,000 px), pixel type (8-bit, 16-bit, RGB), line width (1-6 px), sampling
 * (every hull pixel, traced, sparse) and noise (0-2 % of its points).
 */
public final class FuzzCases {
    /** Relative weights of the kinds, in the order of FuzzCase.Kind. */
    private static final int[] WEIGHTS = {45, 5, 5, 7, 8, 6, 6, 3, 4, 3, 8};
    private static final int MAX_PARTS = 10;
    private static final int MAX_OBJECT = 2000;
    /** Most specks of a noise-only slice, so that a huge canvas stays a few MB of points. */
    private static final int MAX_SPECKS = 100_000;

    private FuzzCases() {
    }

    public static FuzzCase draw(long seed, int index) {
        Random rng = new Random(mix(seed, index));
        FuzzCase.Kind kind = FuzzCase.Kind.values()[weighted(rng, WEIGHTS)];
        FuzzCase.PixelType type = FuzzCase.PixelType.values()[weighted(rng, new int[] {2, 1, 1})];
        int w = canvasSide(rng);
        int h = clamp((int) Math.round(w * (0.5 + 1.5 * rng.nextDouble())), 12, 9000);
        int lineWidth = rng.nextDouble() < 0.7 ? 1 : 2 + rng.nextInt(5);
        Style style = new Style(rng);
        int[][] slices;
        switch (kind) {
            case LINE:
                slices = new int[][] {line(rng, w, h, null), null};
                slices[1] = line(rng, w, h, slices[0]);
                break;
            case DOTS:
                slices = new int[][] {dots(rng, w, h, 1 + rng.nextInt(20)), dots(rng, w, h, 1 + rng.nextInt(20))};
                break;
            case NOISE_ONLY:
                int specks = (int) Math.min(MAX_SPECKS, (0.0005 + 0.02 * rng.nextDouble()) * w * h) + 1;
                slices = new int[][] {dots(rng, w, h, specks), dots(rng, w, h, specks)};
                break;
            default:
                slices = object(rng, kind, w, h, style);
        }
        int[][] out = new int[slices.length][];
        for (int s = 0; s < slices.length; s++) {
            IntList p = new IntList();
            p.addAll(slices[s]);
            if (kind != FuzzCase.Kind.DOTS && kind != FuzzCase.Kind.NOISE_ONLY) {
                addNoise(rng, p, w, h, style.noise);
            }
            out[s] = thickened(p.toArray(), lineWidth, w, h);
        }
        boolean light = kind == FuzzCase.Kind.INVERTED;
        boolean lut = light && rng.nextBoolean();
        String name = String.format(Locale.ROOT, "fuzz-%d-%05d-%s-%s-%dx%d-%dpx-%s", seed, index,
                kind.name().toLowerCase(Locale.ROOT).replace('_', '-'), type.name().toLowerCase(Locale.ROOT), w, h,
                lineWidth, style.label());
        return new FuzzCase(name, kind, w, h, out, type, light, lut);
    }

    /** How an object's hull becomes points. */
    private static final class Style {
        final Sampling sampling;
        /** Share of the dense points kept, 1 for all. */
        final double keep;
        /** Noise points as a share of the hull points. */
        final double noise;

        Style(Random rng) {
            double u = rng.nextDouble();
            sampling = u < 0.3 ? Sampling.TRACED : Sampling.DENSE;
            keep = u >= 0.8 ? 0.05 + 0.25 * rng.nextDouble() : 1;
            noise = rng.nextBoolean() ? 0 : 0.02 * rng.nextDouble();
        }

        String label() {
            String s = keep < 1 ? "sparse" : sampling.name().toLowerCase(Locale.ROOT);
            return noise > 0 ? s + String.format(Locale.ROOT, "-noise%.1f%%", 100 * noise) : s;
        }
    }

    /** 10 % tiny (12-40 px), 85 % 40-1,500 px, 5 % huge (2,000-9,000 px), log-uniform within each. */
    private static int canvasSide(Random rng) {
        double u = rng.nextDouble();
        double lo = u < 0.10 ? 12 : u < 0.95 ? 40 : 2000, hi = u < 0.10 ? 40 : u < 0.95 ? 1500 : 9000;
        return (int) Math.round(lo * Math.pow(hi / lo, rng.nextDouble()));
    }

    /** The object kinds: a random model posed twice, drawn on the canvas, and changed as the kind says. */
    private static int[][] object(Random rng, FuzzCase.Kind kind, int w, int h, Style style) {
        ArticulatedModel model = RandomModels.draw(rng, MAX_PARTS);
        double size = Math.min(w, h) * (0.3 + 0.7 * rng.nextDouble());
        if (rng.nextDouble() < 0.05) {
            size *= 1.5; // larger than the canvas: the border cuts it
        }
        size = Math.max(8, Math.min(MAX_OBJECT, size));
        double scale = size / (2 * RandomModels.reach(model));
        ArticulatedModel m = model.scaled(scale);
        int c = (int) Math.ceil(size / 2) + 4, side = 2 * c + 1;
        int n = m.partCount();
        double[] j1 = new double[n], j2 = new double[n];
        for (int i = 1; i < n; i++) {
            j1[i] = -60 + 120 * rng.nextDouble();
            double change = rng.nextDouble() < 0.1 ? 0 : (10 + 80 * rng.nextDouble()) * (rng.nextBoolean() ? 1 : -1);
            j2[i] = kind == FuzzCase.Kind.FOLDED ? (rng.nextBoolean() ? 1 : -1) * (120 + 30 * rng.nextDouble())
                    : j1[i] + change;
        }
        double a1 = 360 * rng.nextDouble();
        double a2 = a1 + (rng.nextBoolean() ? -20 + 40 * rng.nextDouble() : 360 * rng.nextDouble());
        HullRenderer renderer = new HullRenderer(side, side);
        RenderedPose p1 = renderer.render(m, new Pose(c, c, a1, j1), style.sampling, 0, rng);
        RenderedPose p2 = renderer.render(m, new Pose(c, c, a2, j2), style.sampling, 0, rng);
        int ox = w / 2 - c + (int) ((rng.nextDouble() - 0.5) * 0.2 * w);
        int oy = h / 2 - c + (int) ((rng.nextDouble() - 0.5) * 0.2 * h);
        int sx = (int) ((rng.nextDouble() - 0.5) * 0.5 * size), sy = (int) ((rng.nextDouble() - 0.5) * 0.5 * size);
        int[] first = placed(p1, ox, oy, w, h, style.keep, rng, 0, 0, 0);
        switch (kind) {
            case STILL:
                return new int[][] {first, first.clone()};
            case MIRRORED:
                int[] mirrored = first.clone();
                for (int k = 0; k < mirrored.length; k += 2) {
                    mirrored[k] = w - 1 - mirrored[k];
                }
                return new int[][] {first, mirrored};
            case EMPTY_SLICE:
                return new int[][] {first, new int[0]};
            case SLICE_COUNT:
                return rng.nextBoolean() ? new int[][] {first}
                        : new int[][] {first, placed(p2, ox + sx, oy + sy, w, h, style.keep, rng, 0, 0, 0), first};
            case FAR_PART:
                // one part, off by half the canvas from where the others are
                int part = 1 + rng.nextInt(n);
                int fx = (rng.nextBoolean() ? 1 : -1) * w / 2, fy = (rng.nextBoolean() ? 1 : -1) * h / 2;
                return new int[][] {first, placed(p2, ox + sx, oy + sy, w, h, style.keep, rng, part, fx, fy)};
            default:
                return new int[][] {first, placed(p2, ox + sx, oy + sy, w, h, style.keep, rng, 0, 0, 0)};
        }
    }

    /**
     * The points of a rendered pose, moved by (ox, oy), those of part
     * {@code part} by (fx, fy) more, each kept with probability {@code keep};
     * what falls off the canvas is cut.
     */
    private static int[] placed(RenderedPose p, int ox, int oy, int w, int h, double keep, Random rng, int part,
            int fx, int fy) {
        IntList out = new IntList();
        for (int i = 0; i < p.size(); i++) {
            if (keep < 1 && rng.nextDouble() >= keep) {
                continue;
            }
            boolean far = part > 0 && p.truth(i) == part;
            int x = p.x(i) + ox + (far ? fx : 0), y = p.y(i) + oy + (far ? fy : 0);
            if (x >= 0 && y >= 0 && x < w && y < h) {
                out.add(x);
                out.add(y);
            }
        }
        return out.toArray();
    }

    /** A straight line one pixel wide; with {@code other} given, the same line turned and moved. */
    private static int[] line(Random rng, int w, int h, int[] other) {
        double x0, y0, x1, y1;
        if (other == null || other.length < 4) {
            x0 = rng.nextDouble() * w;
            y0 = rng.nextDouble() * h;
            double len = 5 + rng.nextDouble() * Math.max(w, h), a = rng.nextDouble() * Math.PI;
            x1 = x0 + len * Math.cos(a);
            y1 = y0 + len * Math.sin(a);
        } else {
            int n = other.length;
            double cx = 0.5 * (other[0] + other[n - 2]) + (rng.nextDouble() - 0.5) * 0.2 * w;
            double cy = 0.5 * (other[1] + other[n - 1]) + (rng.nextDouble() - 0.5) * 0.2 * h;
            double half = 0.5 * Math.hypot(other[n - 2] - other[0], other[n - 1] - other[1]);
            double a = rng.nextDouble() * Math.PI;
            x0 = cx - half * Math.cos(a);
            y0 = cy - half * Math.sin(a);
            x1 = cx + half * Math.cos(a);
            y1 = cy + half * Math.sin(a);
        }
        IntList out = new IntList();
        int steps = (int) Math.ceil(Math.hypot(x1 - x0, y1 - y0)) + 1;
        for (int k = 0; k <= steps; k++) {
            double t = k / (double) steps;
            int x = (int) Math.round(x0 + t * (x1 - x0)), y = (int) Math.round(y0 + t * (y1 - y0));
            if (x >= 0 && y >= 0 && x < w && y < h) {
                out.add(x);
                out.add(y);
            }
        }
        return out.toArray();
    }

    private static int[] dots(Random rng, int w, int h, int count) {
        int[] out = new int[2 * count];
        for (int k = 0; k < count; k++) {
            out[2 * k] = rng.nextInt(w);
            out[2 * k + 1] = rng.nextInt(h);
        }
        return out;
    }

    /** Specks anywhere on the canvas, {@code share} of the points there are. */
    private static void addNoise(Random rng, IntList points, int w, int h, double share) {
        int count = (int) Math.round(share * points.size() / 2);
        for (int k = 0; k < count; k++) {
            points.add(rng.nextInt(w));
            points.add(rng.nextInt(h));
        }
    }

    /** Every point grown to a square of {@code width} px, cut at the canvas, each pixel once, in raster order. */
    static int[] thickened(int[] points, int width, int w, int h) {
        int lo = -(width - 1) / 2, hi = width / 2;
        long[] keys = new long[points.length / 2 * width * width];
        int n = 0;
        for (int k = 0; k < points.length; k += 2) {
            for (int dy = lo; dy <= hi; dy++) {
                for (int dx = lo; dx <= hi; dx++) {
                    int x = points[k] + dx, y = points[k + 1] + dy;
                    if (x >= 0 && y >= 0 && x < w && y < h) {
                        keys[n++] = (long) y * w + x;
                    }
                }
            }
        }
        Arrays.sort(keys, 0, n);
        IntList out = new IntList();
        for (int k = 0; k < n; k++) {
            if (k == 0 || keys[k] != keys[k - 1]) {
                out.add((int) (keys[k] % w));
                out.add((int) (keys[k] / w));
            }
        }
        return out.toArray();
    }

    private static int weighted(Random rng, int[] weights) {
        int total = 0;
        for (int v : weights) {
            total += v;
        }
        int u = rng.nextInt(total);
        for (int k = 0; k < weights.length; k++) {
            u -= weights[k];
            if (u < 0) {
                return k;
            }
        }
        return weights.length - 1;
    }

    private static int clamp(int v, int lo, int hi) {
        return Math.max(lo, Math.min(hi, v));
    }

    /** A seed of its own for every case, from the campaign's seed and the case's index. */
    private static long mix(long seed, int index) {
        long z = seed * 0x9E3779B97F4A7C15L + index * 0xD1B54A32D192ED03L;
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }
}
