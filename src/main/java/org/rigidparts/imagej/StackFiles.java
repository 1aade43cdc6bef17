package org.rigidparts.imagej;

import ij.ImagePlus;
import ij.ImageStack;
import ij.io.FileInfo;
import ij.io.FileSaver;
import ij.io.Opener;
import ij.process.ByteProcessor;
import ij.process.ShortProcessor;
import java.io.File;
import java.io.IOException;
import org.rigidparts.core.InputException;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.Segmentation;

/** Reading and writing the TIFF stacks of the CLI and the test data, through ImageJ's own codecs. */
public final class StackFiles {
    private StackFiles() {
    }

    /**
     * Opens an image file, refusing with one clear sentence what cannot be
     * read or would not fit in memory.
     */
    public static ImagePlus open(File file) {
        if (!file.exists()) {
            throw new InputException("File not found: " + file + ".");
        }
        if (!file.isFile() || !file.canRead()) {
            throw new InputException("Cannot read " + file + ".");
        }
        checkFitsInMemory(file);
        Opener opener = new Opener();
        ImagePlus imp = null;
        // a format ImageJ does not know would also get ImageJ's own message, printed to the
        // console when headless, beside this one: refuse it before opening
        if (opener.getFileType(file.getAbsolutePath()) != Opener.UNKNOWN) {
            try {
                imp = opener.openImage(file.getAbsolutePath());
            } catch (RuntimeException | OutOfMemoryError e) {
                imp = null;
            }
        }
        if (imp == null) {
            throw new InputException("Cannot read " + file + " as an image (a TIFF stack is expected).");
        }
        return imp;
    }

    private static void checkFitsInMemory(File file) {
        String name = file.getName().toLowerCase(java.util.Locale.ROOT);
        if (!(name.endsWith(".tif") || name.endsWith(".tiff"))) {
            return;
        }
        FileInfo[] info;
        try {
            info = new Opener().getTiffFileInfo(file.getAbsolutePath());
        } catch (RuntimeException e) {
            return; // let the opener report it
        }
        if (info == null || info.length == 0) {
            return;
        }
        long images = Math.max(info.length, info[0].nImages);
        long bytes = (long) info[0].width * info[0].height * images * Math.max(1, info[0].getBytesPerPixel());
        long available = Runtime.getRuntime().maxMemory();
        // The pixels, the point masks and the point sets need about three times the raw size.
        if (bytes * 3 > available) {
            throw new InputException(String.format(java.util.Locale.ROOT,
                    "%s is too large for memory: %d x %d x %d pixels need about %d MB, but only %d MB are available.",
                    file, info[0].width, info[0].height, images, bytes * 3 >> 20, available >> 20));
        }
    }

    /** A two-slice 8-bit stack: black (0) points on white (255). */
    public static ImagePlus hullStack(String title, int width, int height, PointSet pose1, PointSet pose2) {
        ImageStack stack = new ImageStack(width, height);
        for (PointSet p : new PointSet[] {pose1, pose2}) {
            ByteProcessor bp = new ByteProcessor(width, height);
            bp.setValue(255);
            bp.fill();
            for (int i = 0; i < p.size(); i++) {
                bp.set((int) Math.round(p.x(i)), (int) Math.round(p.y(i)), 0);
            }
            stack.addSlice(bp);
        }
        stack.setSliceLabel("pose 1", 1);
        stack.setSliceLabel("pose 2", 2);
        return new ImagePlus(title, stack);
    }

    /** A two-slice 16-bit stack holding {@code labels[pose][i]} at point i of each pose. */
    public static ImagePlus labelStack(String title, int width, int height, PointSet pose1, PointSet pose2,
            int[] labels1, int[] labels2) {
        ImageStack stack = new ImageStack(width, height);
        int max = 0;
        PointSet[] poses = {pose1, pose2};
        int[][] labels = {labels1, labels2};
        for (int s = 0; s < 2; s++) {
            ShortProcessor sp = new ShortProcessor(width, height);
            for (int i = 0; i < poses[s].size(); i++) {
                sp.set((int) Math.round(poses[s].x(i)), (int) Math.round(poses[s].y(i)), labels[s][i]);
                max = Math.max(max, labels[s][i]);
            }
            stack.addSlice(sp);
        }
        stack.setSliceLabel("pose 1", 1);
        stack.setSliceLabel("pose 2", 2);
        ImagePlus imp = new ImagePlus(title, stack);
        imp.setDisplayRange(0, Math.max(1, max));
        return imp;
    }

    /** The label stack of a segmentation: 0 = unassigned, k = part k in both slices. */
    public static ImagePlus labelStack(String title, int width, int height, Segmentation s) {
        return labelStack(title, width, height, s.points(1), s.points(2), s.labels(1), s.labels(2));
    }

    /** Reads the label at each point from a two-slice label stack. */
    public static int[] labelsAt(ImagePlus labels, int slice, PointSet points) {
        if (labels.getStackSize() != 2) {
            throw new InputException("The label stack " + labels.getTitle() + " must have 2 slices.");
        }
        ij.process.ImageProcessor ip = labels.getStack().getProcessor(slice);
        int[] out = new int[points.size()];
        for (int i = 0; i < out.length; i++) {
            int x = (int) Math.round(points.x(i)), y = (int) Math.round(points.y(i));
            out[i] = (x < ip.getWidth() && y < ip.getHeight()) ? (int) ip.getPixelValue(x, y) : 0;
        }
        return out;
    }

    /**
     * Saves an 8- or 16-bit stack as a deflate-compressed TIFF that ImageJ
     * opens as a stack; used for the committed test data.
     */
    public static void saveCompressed(ImagePlus imp, File file) throws IOException {
        int bits = imp.getBitDepth();
        if (bits != 8 && bits != 16) {
            throw new IOException("only 8- and 16-bit stacks can be saved compressed");
        }
        java.util.List<int[]> pages = new java.util.ArrayList<>();
        for (int s = 1; s <= imp.getStackSize(); s++) {
            ij.process.ImageProcessor ip = imp.getStack().getProcessor(s);
            int[] page = new int[ip.getPixelCount()];
            for (int i = 0; i < page.length; i++) {
                page[i] = ip.get(i);
            }
            pages.add(page);
        }
        org.rigidparts.io.DeflateTiff.write(file, imp.getWidth(), imp.getHeight(), bits, pages);
    }

    public static void save(ImagePlus imp, File file) throws IOException {
        File dir = file.getAbsoluteFile().getParentFile();
        if (dir != null && !dir.isDirectory() && !dir.mkdirs()) {
            throw new IOException("cannot create folder " + dir);
        }
        boolean ok = imp.getStackSize() > 1 ? new FileSaver(imp).saveAsTiffStack(file.getAbsolutePath())
                : new FileSaver(imp).saveAsTiff(file.getAbsolutePath());
        if (!ok) {
            throw new IOException("cannot write " + file);
        }
    }
}
