package org.rigidparts.plugin;

import ij.WindowManager;
import ij.gui.ImageWindow;
import java.awt.Dimension;
import java.awt.Frame;
import java.awt.Rectangle;
import java.awt.Toolkit;
import java.awt.Window;

/**
 * Places the result windows beside the image, each below the last: the Rigid
 * Parts table, the Joints table and the Log, so that none hides another.
 * Windows that are not open, and a display too small for the column, are
 * left as ImageJ put them.
 */
final class ResultWindows {
    static final String[] TITLES = {ResultTables.PARTS_TITLE, ResultTables.JOINTS_TITLE, "Log"};
    private static final int GAP = 8;

    private ResultWindows() {
    }

    static void tile(ij.ImagePlus imp) {
        ImageWindow iw = imp.getWindow();
        if (iw == null || java.awt.GraphicsEnvironment.isHeadless()) {
            return;
        }
        Dimension screen = Toolkit.getDefaultToolkit().getScreenSize();
        Rectangle image = iw.getBounds();
        int x = image.x + image.width + GAP, y = image.y;
        for (String title : TITLES) {
            Window w = window(title);
            if (w == null) {
                continue;
            }
            Rectangle b = w.getBounds();
            int left = x + b.width <= screen.width ? x : Math.max(0, screen.width - b.width);
            if (y + Math.min(b.height, 120) > screen.height) {
                return;
            }
            w.setLocation(left, y);
            y += b.height + GAP;
        }
    }

    private static Window window(String title) {
        Frame f = WindowManager.getFrame(title);
        return f != null ? f : WindowManager.getWindow(title);
    }
}
