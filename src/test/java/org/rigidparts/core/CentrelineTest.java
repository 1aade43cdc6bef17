package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class CentrelineTest {
    /** The pixels of a ring of the given mid radius drawn with a pen {@code width} px wide. */
    static PointSet ring(double radius, int width) {
        IntList xs = new IntList(), ys = new IntList();
        int reach = (int) Math.ceil(radius + width);
        for (int y = -reach; y <= reach; y++) {
            for (int x = -reach; x <= reach; x++) {
                double d = Math.hypot(x, y) - radius;
                if (d >= -width / 2.0 && d < width / 2.0) {
                    xs.add(x + 200);
                    ys.add(y + 200);
                }
            }
        }
        double[] x = new double[xs.size()], y = new double[ys.size()];
        for (int i = 0; i < x.length; i++) {
            x[i] = xs.get(i);
            y[i] = ys.get(i);
        }
        return new PointSet(x, y);
    }

    @Test
    void measuresThePenWidth() {
        assertEquals(1.0, Centreline.width(ring(60, 1), 1), 0.15);
        // a curved band's raster edges hold fewer full blocks: wider pens measure low
        for (int w = 2; w <= 5; w++) {
            double measured = Centreline.width(ring(60, w), 1);
            assertTrue(measured > 0.75 * w && measured < w + 0.5, "pen " + w + " measures " + measured);
        }
    }

    @Test
    void leavesThinLinesAlone() {
        PointSet thin = ring(60, 1);
        assertSame(thin, Centreline.of(thin, 1));
    }

    @Test
    void leavesAnOutlineWithAFilledStrokeAlone() {
        // as a filled silhouette loads: a body's outline a pixel wide, a thin limb kept as its filled stroke
        PointSet outline = ring(60, 1), limb = ring(20, 4);
        double[] x = new double[outline.size() + limb.size()], y = new double[x.length];
        for (int i = 0; i < x.length; i++) {
            PointSet from = i < outline.size() ? outline : limb;
            int k = i < outline.size() ? i : i - outline.size();
            x[i] = from.x(k);
            y[i] = from.y(k);
        }
        PointSet both = new PointSet(x, y);
        assertTrue(Centreline.width(both, 1) > Centreline.THIN, "wide on average");
        assertSame(both, Centreline.of(both, 1));
    }

    @Test
    void movesAThickBandOntoItsMidline() {
        for (int w = 2; w <= 5; w++) {
            PointSet band = ring(60, w);
            PointSet mid = Centreline.of(band, 1);
            assertEquals(band.size(), mid.size());
            double worst = 0;
            for (int i = 0; i < mid.size(); i++) {
                worst = Math.max(worst, Math.abs(Math.hypot(mid.x(i) - 200, mid.y(i) - 200) - 60));
            }
            // raster edges leave the band's middle uneven by up to half a pixel
            assertTrue(worst < 0.75, "pen " + w + ": " + worst + " px off the midline");
        }
    }

    @Test
    void aCentredPairIsSampledLikeAThinLineAndLabelsReachEveryPoint() {
        PointSet band = ring(60, 4);
        PreparedPair full = PreparedPair.prepare(band, band, SegmentationOptions.defaults());
        PreparedPair mid = full.centred();
        assertTrue(mid.isThinned());
        assertSame(full, full.full().centred().full());
        // a ring of radius 60 sampled one pixel apart
        double length = 2 * Math.PI * 60;
        assertTrue(mid.object(1).size() > 0.6 * length && mid.object(1).size() < 1.1 * length,
                "working points " + mid.object(1).size());
        assertEquals(1.0, mid.resolution(), 0.25);
        int[] labels = new int[mid.object(1).size()];
        for (int k = 0; k < labels.length; k++) {
            labels[k] = mid.object(1).x(k) < 200 ? 1 : 2;
        }
        int[] input = mid.inputLabels(1, labels);
        assertEquals(band.size(), input.length);
        for (int i = 0; i < band.size(); i++) {
            int want = band.x(i) < 199 ? 1 : band.x(i) > 201 ? 2 : input[i];
            assertEquals(want, input[i], "point " + i);
        }
    }
}
