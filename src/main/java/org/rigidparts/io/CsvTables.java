package org.rigidparts.io;

import java.io.BufferedReader;
import java.io.BufferedWriter;
import java.io.File;
import java.io.IOException;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.rigidparts.core.InputException;
import org.rigidparts.core.Joint;
import org.rigidparts.core.Part;
import org.rigidparts.core.RigidTransform;
import org.rigidparts.core.Segmentation;
import org.rigidparts.eval.TrueJoint;

/** The CSV tables of parts and joints, written and read with a fixed dot decimal separator. */
public final class CsvTables {
    /**
     * {@code explained} is the share of the part's points its motion
     * explains (Confidence). The last four columns are the same on every row:
     * whether the result is reliable and whether the search stopped at its
     * time limit (yes or no), and how the image was read (InputReading:
     * dark_on_light or light_on_dark; lines or filled).
     */
    public static final String PARTS_HEADER = "part,points1,points2,rotation_deg,tx,ty,residual,explained,reliable,"
            + "stopped_at_time_limit,polarity,hull";
    public static final String JOINTS_HEADER = "joint,part_a,part_b,x1,y1,x2,y2";
    public static final String TRUE_JOINTS_HEADER = "joint,part_a,part_b,x1,y1,x2,y2,radius";

    private CsvTables() {
    }

    public static void writeParts(File file, Segmentation s) throws IOException {
        try (Writer w = open(file)) {
            w.write(PARTS_HEADER + "\n");
            String perStack = (s.reliable() ? "yes" : "no") + "," + (s.stoppedAtTimeLimit() ? "yes" : "no") + ","
                    + s.input().polarityLabel() + "," + s.input().hullLabel();
            for (Part p : s.parts()) {
                w.write(String.format(Locale.ROOT, "%d,%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%s%n", p.id(), p.pointsInPose1(),
                        p.pointsInPose2(), p.transform().angleDegrees(), p.transform().tx(), p.transform().ty(),
                        p.residual(), s.confidence().part(p.id()), perStack));
            }
        }
    }

    public static void writeJoints(File file, List<Joint> joints) throws IOException {
        try (Writer w = open(file)) {
            w.write(JOINTS_HEADER + "\n");
            for (Joint j : joints) {
                w.write(String.format(Locale.ROOT, "%d,%d,%d,%.3f,%.3f,%.3f,%.3f%n", j.id(), j.partA(), j.partB(),
                        j.x1(), j.y1(), j.x2(), j.y2()));
            }
        }
    }

    /** A coordinate as the joint tables store it: to three decimals. */
    public static double stored(double v) {
        return Double.parseDouble(String.format(Locale.ROOT, "%.3f", v));
    }

    public static void writeTrueJoints(File file, List<TrueJoint> joints) throws IOException {
        try (Writer w = open(file)) {
            w.write(TRUE_JOINTS_HEADER + "\n");
            int id = 1;
            for (TrueJoint j : joints) {
                w.write(String.format(Locale.ROOT, "%d,%d,%d,%.3f,%.3f,%.3f,%.3f,%.3f%n", id++, j.partA(),
                        j.partB(), j.x(1), j.y(1), j.x(2), j.y(2), j.radius()));
            }
        }
    }

    /** Reads a joints table: the columns of {@link #JOINTS_HEADER}, found by name. */
    public static List<Joint> readJoints(File file) {
        List<Joint> out = new ArrayList<>();
        for (double[] r : rows(file, new String[] {"joint", "part_a", "part_b", "x1", "y1", "x2", "y2"})) {
            out.add(new Joint((int) r[0], (int) r[1], (int) r[2], r[3], r[4], r[5], r[6]));
        }
        return out;
    }

    public static final String TRUE_MOTIONS_HEADER = "part,rotation_deg,tx,ty";

    /** Writes the true motion of each part (index = label, 0 unused), as the parts table has them. */
    public static void writeTrueMotions(File file, RigidTransform[] motions) throws IOException {
        try (Writer w = open(file)) {
            w.write(TRUE_MOTIONS_HEADER + "\n");
            for (int k = 1; k < motions.length; k++) {
                w.write(k + "," + motionColumns(motions[k]) + "\n");
            }
        }
    }

    /** A motion as {@link #writeTrueMotions} stores it. */
    public static RigidTransform stored(RigidTransform t) {
        String[] v = motionColumns(t).split(",");
        return new RigidTransform(Math.toRadians(Double.parseDouble(v[0])), Double.parseDouble(v[1]),
                Double.parseDouble(v[2]));
    }

    /** rotation_deg, tx, ty of a motion, to a nanodegree and a micropixel. */
    private static String motionColumns(RigidTransform t) {
        return String.format(Locale.ROOT, "%.9f,%.6f,%.6f", Math.toDegrees(t.angle()), t.tx(), t.ty());
    }

    /** Reads a true-motions table: per label from 1 its motion (index 0 unused, null where a row is missing). */
    public static RigidTransform[] readTrueMotions(File file) {
        List<double[]> rows = rows(file, TRUE_MOTIONS_HEADER.split(","));
        int max = 0;
        for (double[] r : rows) {
            max = Math.max(max, (int) r[0]);
        }
        RigidTransform[] out = new RigidTransform[max + 1];
        out[0] = RigidTransform.IDENTITY;
        for (double[] r : rows) {
            if (r[0] >= 1) {
                out[(int) r[0]] = new RigidTransform(Math.toRadians(r[1]), r[2], r[3]);
            }
        }
        return out;
    }

    /** Reads a ground-truth joints table with its radius column. */
    public static List<TrueJoint> readTrueJoints(File file) {
        List<TrueJoint> out = new ArrayList<>();
        for (double[] r : rows(file, new String[] {"part_a", "part_b", "x1", "y1", "x2", "y2", "radius"})) {
            out.add(new TrueJoint((int) r[0], (int) r[1], r[2], r[3], r[4], r[5], r[6]));
        }
        return out;
    }

    private static List<double[]> rows(File file, String[] columns) {
        List<String> lines;
        try {
            lines = Files.readAllLines(file.toPath(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new InputException("Cannot read " + file + ".");
        }
        if (lines.isEmpty()) {
            throw new InputException(file + " is empty; a header line is expected.");
        }
        List<String> header = Arrays.asList(lines.get(0).trim().split(","));
        int[] col = new int[columns.length];
        for (int c = 0; c < columns.length; c++) {
            col[c] = header.indexOf(columns[c]);
            if (col[c] < 0) {
                throw new InputException(file + " has no column \"" + columns[c] + "\".");
            }
        }
        List<double[]> out = new ArrayList<>();
        for (int i = 1; i < lines.size(); i++) {
            String line = lines.get(i).trim();
            if (line.isEmpty()) {
                continue;
            }
            String[] cells = line.split(",");
            double[] r = new double[columns.length];
            for (int c = 0; c < columns.length; c++) {
                try {
                    r[c] = Double.parseDouble(cells[col[c]]);
                } catch (RuntimeException e) {
                    throw new InputException(file + " line " + (i + 1) + ": \"" + columns[c] + "\" is not a number.");
                }
            }
            out.add(r);
        }
        return out;
    }

    private static Writer open(File file) throws IOException {
        File dir = file.getAbsoluteFile().getParentFile();
        if (dir != null && !dir.isDirectory() && !dir.mkdirs()) {
            throw new IOException("cannot create folder " + dir);
        }
        return new BufferedWriter(new OutputStreamWriter(Files.newOutputStream(file.toPath()),
                StandardCharsets.UTF_8));
    }
}
