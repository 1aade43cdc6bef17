package org.rigidparts.imagej;

import ij.ImagePlus;
import java.io.File;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import org.rigidparts.core.InputException;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.eval.GroundTruth;
import org.rigidparts.eval.TrueJoint;
import org.rigidparts.generate.GeneratedCase;
import org.rigidparts.io.CsvTables;

/**
 * A test case on disk: {@code <name>.tif} (2-slice 8-bit hull, or silhouette for a filled case),
 * {@code <name>-truth.tif} (2-slice 16-bit true labels) and
 * {@code <name>-truth.csv} (true joints in both slices).
 */
public final class CaseFiles {
    private final String name;
    private final int width;
    private final int height;
    private final PointSet pose1;
    private final PointSet pose2;
    private final GroundTruth truth;

    private CaseFiles(String name, int width, int height, PointSet pose1, PointSet pose2, GroundTruth truth) {
        this.name = name;
        this.width = width;
        this.height = height;
        this.pose1 = pose1;
        this.pose2 = pose2;
        this.truth = truth;
    }

    public String name() {
        return name;
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    public PointSet points(int pose) {
        return pose == 1 ? pose1 : pose2;
    }

    public GroundTruth truth() {
        return truth;
    }

    /** Whether {@code hull} has the truth files beside it. */
    public static boolean hasTruth(File hull) {
        return truthImage(hull).isFile() && truthJoints(hull).isFile();
    }

    public static File truthImage(File hull) {
        return new File(hull.getParentFile(), stem(hull) + "-truth.tif");
    }

    /** The true motions beside a generated case ({@code <stem>-truth-motions.csv}); optional. */
    public static File truthMotions(File hull) {
        return new File(hull.getParentFile(), stem(hull) + "-truth-motions.csv");
    }

    public static File truthJoints(File hull) {
        return new File(hull.getParentFile(), stem(hull) + "-truth.csv");
    }

    /** File name without its extension. */
    public static String stem(File f) {
        String n = f.getName();
        int dot = n.lastIndexOf('.');
        return dot > 0 ? n.substring(0, dot) : n;
    }

    /** Every case in a folder: the .tif files that have truth files beside them, sorted by name. */
    public static List<File> casesIn(File dir) {
        List<File> out = new ArrayList<>();
        File[] files = dir.listFiles();
        if (files == null) {
            return out;
        }
        java.util.Arrays.sort(files);
        for (File f : files) {
            String n = f.getName();
            if (n.endsWith(".tif") && !n.endsWith("-truth.tif") && !n.endsWith("-labels.tif") && hasTruth(f)) {
                out.add(f);
            }
        }
        return out;
    }

    public static CaseFiles read(File hull) {
        if (!hasTruth(hull)) {
            throw new InputException("No ground truth beside " + hull + ": expected " + truthImage(hull).getName()
                    + " and " + truthJoints(hull).getName() + ".");
        }
        ImagePlus imp = StackFiles.open(hull);
        PointSet[] poses = ImagePoints.fromStack(imp);
        ImagePlus labels = StackFiles.open(truthImage(hull));
        int[] t1 = StackFiles.labelsAt(labels, 1, poses[0]);
        int[] t2 = StackFiles.labelsAt(labels, 2, poses[1]);
        List<TrueJoint> joints = CsvTables.readTrueJoints(truthJoints(hull));
        File motions = truthMotions(hull);
        return new CaseFiles(stem(hull), imp.getWidth(), imp.getHeight(), poses[0], poses[1],
                new GroundTruth(t1, t2, joints, motions.isFile() ? CsvTables.readTrueMotions(motions) : null));
    }

    /** Writes the four files of a generated case into {@code dir}. */
    public static void write(GeneratedCase c, File dir) throws IOException {
        String name = c.spec().name();
        ImagePlus[] images = images(c);
        StackFiles.saveCompressed(images[0], new File(dir, name + ".tif"));
        StackFiles.saveCompressed(images[1], new File(dir, name + "-truth.tif"));
        CsvTables.writeTrueJoints(new File(dir, name + "-truth.csv"), c.truth().joints());
        CsvTables.writeTrueMotions(new File(dir, name + "-truth-motions.csv"), c.trueMotions());
    }

    /**
     * A generated case as {@link #read} would give it once written: its
     * points in the stack's raster order, with the joints as the table
     * stores them, so that a pipeline sees exactly what it sees from the
     * files.
     */
    public static CaseFiles of(GeneratedCase c) {
        ImagePlus[] images = images(c);
        PointSet[] poses = ImagePoints.fromStack(images[0]);
        int[] t1 = StackFiles.labelsAt(images[1], 1, poses[0]);
        int[] t2 = StackFiles.labelsAt(images[1], 2, poses[1]);
        List<TrueJoint> joints = new ArrayList<>();
        for (TrueJoint j : c.truth().joints()) {
            joints.add(new TrueJoint(j.partA(), j.partB(), CsvTables.stored(j.x(1)), CsvTables.stored(j.y(1)),
                    CsvTables.stored(j.x(2)), CsvTables.stored(j.y(2)), CsvTables.stored(j.radius())));
        }
        RigidTransform[] motions = c.trueMotions();
        for (int k = 1; k < motions.length; k++) {
            motions[k] = CsvTables.stored(motions[k]);
        }
        return new CaseFiles(c.spec().name(), c.width(), c.height(), poses[0], poses[1],
                new GroundTruth(t1, t2, joints, motions));
    }

    /** The hull stack and the truth's label stack of a generated case. */
    private static ImagePlus[] images(GeneratedCase c) {
        String name = c.spec().name();
        PointSet p1 = c.pose(1).points(), p2 = c.pose(2).points();
        GroundTruth truth = c.truth();
        return new ImagePlus[] {StackFiles.hullStack(name, c.width(), c.height(), c.pose(1).drawn(), c.pose(2).drawn()),
            StackFiles.labelStack(name + "-truth", c.width(), c.height(), p1, p2, truth.labels(1), truth.labels(2))};
    }
}
