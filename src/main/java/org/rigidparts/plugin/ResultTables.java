package org.rigidparts.plugin;

import ij.measure.ResultsTable;
import org.rigidparts.core.Joint;
import org.rigidparts.core.Part;
import org.rigidparts.core.Segmentation;

/** The "Rigid Parts" and "Joints" ResultsTables, one row per part or joint, with a method column. */
public final class ResultTables {
    public static final String PARTS_TITLE = "Rigid Parts";
    public static final String JOINTS_TITLE = "Joints";

    private ResultTables() {
    }

    /** Appends the parts of {@code s} to {@code table}. */
    public static void addParts(ResultsTable table, Segmentation s) {
        for (Part p : s.parts()) {
            table.incrementCounter();
            table.addValue("Method", s.method());
            table.addValue("Part", p.id());
            table.addValue("Points 1", p.pointsInPose1());
            table.addValue("Points 2", p.pointsInPose2());
            table.addValue("Rotation (deg)", p.transform().angleDegrees());
            table.addValue("dx", p.transform().tx());
            table.addValue("dy", p.transform().ty());
            table.addValue("Residual", p.residual());
            table.addValue("Explained", s.confidence().part(p.id()));
            table.addValue("Result reliable", s.reliable() ? "yes" : "no");
            table.addValue("Stopped at time limit", s.stoppedAtTimeLimit() ? "yes" : "no");
            table.addValue("Input", s.input().polarityLabel() + ", " + s.input().hullLabel());
        }
    }

    public static void addJoints(ResultsTable table, Segmentation s) {
        for (Joint j : s.joints()) {
            table.incrementCounter();
            table.addValue("Method", s.method());
            table.addValue("Joint", j.id());
            table.addValue("Part A", j.partA());
            table.addValue("Part B", j.partB());
            table.addValue("X1", j.x1());
            table.addValue("Y1", j.y1());
            table.addValue("X2", j.x2());
            table.addValue("Y2", j.y2());
        }
    }
}
