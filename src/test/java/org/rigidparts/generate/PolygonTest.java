package org.rigidparts.generate;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

/** Polygons cover the pixel centres inside them, convex or not, wherever the frame puts them. */
class PolygonTest {
    private static int covered(PartShape shape, double degrees, double tx, double ty, int side) {
        double a = Math.toRadians(degrees);
        int[] owner = new int[side * side];
        shape.paint(owner, side, side, 1, new double[] {Math.cos(a), Math.sin(a), tx, ty, a});
        int n = 0;
        for (int v : owner) {
            n += v;
        }
        return n;
    }

    @Test
    void aSquareCoversAsManyPixelsAsItsArea() {
        // corners on pixel centres: the centres of x and y 5..14, the far edges left out
        Polygon square = new Polygon(0, 0, 10, 0, 10, 10, 0, 10);
        assertEquals(100, covered(square, 0, 5, 5, 30));
        assertEquals(100, square.doubleArea() / 2, 1e-12);
    }

    @Test
    void aConcaveLCoversItsAreaTurnedOrNot() {
        // an L of three 20 x 20 squares: 1,200 px
        Polygon l = new Polygon(0, 0, 40, 0, 40, 20, 20, 20, 20, 40, 0, 40);
        for (double degrees : new double[] {0, 17, 45, 90, 133}) {
            int n = covered(l, degrees, 60, 60, 120);
            assertEquals(1200, n, 0.04 * 1200, "turned by " + degrees);
        }
        assertEquals(Math.hypot(40, 20), l.reach(), 1e-12);
    }

    @Test
    void aPolygonCutByTheCanvasStopsAtItsBorder() {
        Polygon square = new Polygon(0, 0, 10, 0, 10, 10, 0, 10);
        assertEquals(5 * 10, covered(square, 0, -5, 5, 30)); // x = -5..4: only 0..4 is on the canvas
        assertEquals(100, covered(square.scaled(2).scaled(0.5), 0, 5, 5, 30));
    }

    @Test
    void twoCornersAreNoPolygon() {
        assertThrows(IllegalArgumentException.class, () -> new Polygon(0, 0, 1, 1));
    }
}
