package org.rigidparts.plugin;

import ij.Macro;
import ij.gui.GenericDialog;
import java.util.Locale;
import org.rigidparts.core.InputException;
import org.rigidparts.core.SegmentationOptions;
import org.rigidparts.core.SegmentationOptionsBuilder;

/**
 * The fields of the Segment dialog, each with a macro key (the first word of
 * its label, as ImageJ records it), and their translation to
 * {@link SegmentationOptions}. The dialog and the GUI-free entry point read
 * the same keys, so a recorded macro replays exactly.
 */
public final class PluginOptions {
    static final String[] METHODS = {"feature", "linear", "energy", "both"};
    static final String[] DISTANCES = {"chi2", "L2", "KL"};
    static final String[] LAYOUTS = {"joint", "separate"};
    static final String[] ROTATIONS = {"overlap", "full", "greedy"};

    /** Numeric fields: label (its first word is the macro key), and their default. */
    static final String[][] NUMBERS = {
        {"Grow_radius (px)", "auto"},
        {"Feature_radius (px)", "auto"},
        {"Normal_radius (px)", "auto"},
        {"RANSAC_overlap (px)", "auto"},
        {"RANSAC_iterations", "5000"},
        {"Joint_overlap (px)", "auto"},
        {"Min_weight", "0.3"},
        {"Match_threshold (px^2)", "auto"},
        {"Seed", "1"},
        {"Working_points (per pose; all = every point)",
            String.valueOf(SegmentationOptions.DEFAULT_WORKING_POINTS)},
        {"Time_limit (s; 0 = none)", String.valueOf((int) SegmentationOptions.BATCH_TIME_LIMIT)},
    };

    final String method;
    final SegmentationOptions options;
    final boolean labelStack;
    final boolean tables;
    final boolean debug;
    /** The folder the result files go into, or "" to save nothing. */
    final String saveTo;

    private PluginOptions(String method, SegmentationOptions options, boolean labelStack, boolean tables,
            boolean debug, String saveTo) {
        this.saveTo = saveTo;
        this.method = method;
        this.options = options;
        this.labelStack = labelStack;
        this.tables = tables;
        this.debug = debug;
    }

    static String key(String label) {
        String first = label.split(" ")[0];
        return first.toLowerCase(Locale.ROOT);
    }

    /** Adds every field to a dialog, with its current default. */
    static void addTo(GenericDialog gd) {
        gd.addChoice("Method", METHODS, METHODS[0]);
        gd.addChoice("Distance", DISTANCES, DISTANCES[0]);
        gd.addChoice("Layout", LAYOUTS, LAYOUTS[0]);
        gd.addChoice("Rotation", ROTATIONS, ROTATIONS[0]);
        for (String[] f : NUMBERS) {
            gd.addStringField(f[0], f[1], 8);
        }
        gd.addCheckbox("Label_stack", false);
        gd.addCheckbox("Results_tables", true);
        gd.addCheckbox("Debug_overlays (feature: matches and RANSAC inliers; linear: axes and sub clusters)",
                false);
        // a plain text field: a headless ImageJ has no folder chooser to attach to it
        gd.addStringField("Save_to folder (label stack, tables, picture; empty: none)", "", 24);
        gd.addMessage("'auto' derives a value from the data; Help explains every field.");
        gd.addHelp(help());
    }

    /** The dialog's help, an HTML page in the jar, which ImageJ shows in a window of its own. */
    static String help() {
        try (java.io.InputStream in = PluginOptions.class.getResourceAsStream("dialog-help.html")) {
            if (in == null) {
                return "<html>The help page is missing from this jar.</html>";
            }
            java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream();
            byte[] buffer = new byte[4096];
            for (int n; (n = in.read(buffer)) > 0;) {
                out.write(buffer, 0, n);
            }
            return new String(out.toByteArray(), java.nio.charset.StandardCharsets.UTF_8);
        } catch (java.io.IOException e) {
            return "<html>The help page could not be read: " + e.getMessage() + "</html>";
        }
    }

    /** Reads a shown dialog back into a macro options string, in field order. */
    static String read(GenericDialog gd) {
        StringBuilder b = new StringBuilder();
        b.append("method=").append(gd.getNextChoice());
        b.append(" distance=").append(gd.getNextChoice());
        b.append(" layout=").append(gd.getNextChoice());
        b.append(" rotation=").append(gd.getNextChoice());
        for (String[] f : NUMBERS) {
            b.append(' ').append(key(f[0])).append('=').append(gd.getNextString().trim());
        }
        if (gd.getNextBoolean()) {
            b.append(" label_stack");
        }
        if (gd.getNextBoolean()) {
            b.append(" results_tables");
        }
        if (gd.getNextBoolean()) {
            b.append(" debug_overlays");
        }
        String folder = gd.getNextString().trim();
        if (!folder.isEmpty()) {
            b.append(" save_to=[").append(folder).append(']');
        }
        return b.toString();
    }

    /**
     * Parses a macro options string, e.g. {@code "method=feature distance=L2
     * ransac_iterations=auto results_tables"}. Missing keys take their defaults;
     * bad values are an {@link InputException} naming the field.
     */
    public static PluginOptions parse(String macroOptions) {
        String o = macroOptions == null ? "" : macroOptions + " ";
        String method = choice(o, "method", METHODS);
        SegmentationOptionsBuilder b = SegmentationOptions.builder();
        try {
            b.histogramDistance(choice(o, "distance", DISTANCES));
            b.histogramLayout(choice(o, "layout", LAYOUTS));
            b.jointSearch(choice(o, "rotation", ROTATIONS));
            b.growRadius(number(o, "grow_radius", true));
            b.featureRadius(number(o, "feature_radius", true));
            b.normalRadius(number(o, "normal_radius", true));
            b.ransacOverlap(number(o, "ransac_overlap", true));
            double it = number(o, "ransac_iterations", true);
            if (!Double.isNaN(it)) {
                b.ransacMaxIterations((int) it);
            }
            b.jointOverlap(number(o, "joint_overlap", true));
            double w = number(o, "min_weight", true);
            if (!Double.isNaN(w)) {
                b.minJointWeight(w);
            }
            b.matchThreshold(number(o, "match_threshold", true));
            double seed = number(o, "seed", true);
            if (!Double.isNaN(seed)) {
                b.seed((long) seed);
            }
            double limit = number(o, "time_limit", true);
            b.timeLimitSeconds(Double.isNaN(limit) ? SegmentationOptions.BATCH_TIME_LIMIT : limit);
            String working = Macro.getValue(o, "working_points", "");
            if (working.equalsIgnoreCase("all")) {
                b.workingPoints(0);
            } else if (!working.isEmpty() && !working.equalsIgnoreCase("auto")) {
                b.workingPoints((int) number(o, "working_points", false));
            }
        } catch (IllegalArgumentException e) {
            throw new InputException(Character.toUpperCase(e.getMessage().charAt(0)) + e.getMessage().substring(1)
                    + ".");
        }
        boolean label = o.contains("label_stack ");
        boolean tables = macroOptions == null || o.contains("results_tables ");
        // one image at a time: its runs from RANSAC's runners-up may use every core
        b.threads(Math.max(1, Runtime.getRuntime().availableProcessors()));
        return new PluginOptions(method, b.build(), label, tables, o.contains("debug_overlays "),
                saveTo(macroOptions));
    }

    /** The {@code save_to} folder of macro options, "" for none (also for no options). */
    static String saveTo(String macroOptions) {
        return macroOptions == null ? "" : Macro.getValue(macroOptions + " ", "save_to", "").trim();
    }

    private static String choice(String o, String key, String[] allowed) {
        String v = Macro.getValue(o, key, allowed[0]);
        for (String a : allowed) {
            if (a.equalsIgnoreCase(v)) {
                return a;
            }
        }
        throw new InputException("\"" + v + "\" is not a valid " + key + "; use " + String.join(", ", allowed) + ".");
    }

    /** A number, or NaN for "auto" or a missing key. */
    private static double number(String o, String key, boolean autoAllowed) {
        String v = Macro.getValue(o, key, "auto");
        if (autoAllowed && v.equalsIgnoreCase("auto")) {
            return Double.NaN;
        }
        try {
            return Double.parseDouble(v);
        } catch (NumberFormatException e) {
            throw new InputException("\"" + v + "\" is not a number or auto for " + key + ".");
        }
    }
}
