package org.rigidparts.plugin;

import ij.WindowManager;
import ij.gui.ImageWindow;
import java.awt.Dimension;
import java.awt.Frame;
import java.awt.Rectangle;
import java.awt.Toolkit;
import java.awt.Window;

/**
 * Places the result windows in one column beside the image: the Log (its
 * summary lines), the Rigid Parts table and the Joints table, so that none
 * hides another or the image. Where the column is taller than the display,
 * the tables share what is left below the Log and scroll; where it is
 * wider than the room beside the image, it is narrowed to the room.
 * Windows that are not open are skipped.
 */
final class ResultWindows {
    static final String[] TITLES = {"Log", ResultTables.PARTS_TITLE, ResultTables.JOINTS_TITLE};
    private static final int GAP = 8;
    /** The Log's most height, px, in the column: a few summary lines. */
    private static final int LOG_HEIGHT = 160;
    /** Narrowest and lowest a window is made, px. */
    private static final int MIN_WIDTH = 300;
    private static final int MIN_HEIGHT = 120;

    private ResultWindows() {
    }

    static void tile(ij.ImagePlus imp) {
        ImageWindow iw = imp.getWindow();
        if (iw == null || java.awt.GraphicsEnvironment.isHeadless()) {
            return;
        }
        Dimension screen = Toolkit.getDefaultToolkit().getScreenSize();
        Rectangle image = iw.getBounds();
        java.util.List<Window> column = new java.util.ArrayList<>();
        int wanted = 0;
        for (String title : TITLES) {
            Window w = window(title);
            if (w != null) {
                column.add(w);
                wanted += height(w) + GAP;
            }
        }
        int left = Math.min(image.x + image.width + GAP, Math.max(0, screen.width - MIN_WIDTH));
        int y = image.y, room = screen.height - image.y;
        int tables = column.size() - (window("Log") != null ? 1 : 0);
        int logHeight = window("Log") != null ? height(window("Log")) + GAP : 0;
        int share = tables == 0 ? 0 : Math.max(MIN_HEIGHT, (room - logHeight) / tables - GAP);
        for (Window w : column) {
            int h = height(w);
            if (wanted > room && !isLog(w)) {
                h = Math.min(h, share);
            }
            int width = Math.max(MIN_WIDTH, Math.min(w.getWidth(), screen.width - left));
            w.setBounds(left, y, width, h);
            y += h + GAP;
        }
    }

    private static boolean isLog(Window w) {
        return w == window("Log");
    }

    /** The height a window takes in the column: its own, the Log's at most {@link #LOG_HEIGHT}. */
    private static int height(Window w) {
        return isLog(w) ? Math.min(w.getHeight(), LOG_HEIGHT) : w.getHeight();
    }

    private static Window window(String title) {
        Frame f = WindowManager.getFrame(title);
        return f != null ? f : WindowManager.getWindow(title);
    }
}
