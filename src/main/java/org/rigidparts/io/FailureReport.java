package org.rigidparts.io;

import java.io.File;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import org.rigidparts.core.InputException;

/**
 * Why one input failed, as its user should hear it: bad input in its own
 * sentence, memory with a hint, and anything else as what it is, a bug of
 * ours, with its trace in {@code <stem>-error.txt} for the report. Shared by
 * the CLI's batches and the plugin's {@code save_to}, so that one failing
 * file never stops the others.
 */
public final class FailureReport {
    /** What kind of failure it was. */
    public enum Kind {
        /** The input cannot be segmented: an {@link InputException}'s sentence says why. */
        INPUT,
        /** The input needs more memory than Java has. */
        MEMORY,
        /** Anything else: a bug. */
        INTERNAL
    }

    private final Kind kind;
    private final Throwable cause;

    private FailureReport(Kind kind, Throwable cause) {
        this.kind = kind;
        this.cause = cause;
    }

    public static FailureReport of(Throwable t) {
        Kind k = t instanceof InputException ? Kind.INPUT : t instanceof OutOfMemoryError ? Kind.MEMORY : Kind.INTERNAL;
        return new FailureReport(k, t);
    }

    public Kind kind() {
        return kind;
    }

    public Throwable cause() {
        return cause;
    }

    /**
     * One sentence for the user. {@code memoryHint} says how to give Java
     * more memory where the caller runs (the -Xmx flag, ImageJ's options).
     */
    public String sentence(String memoryHint) {
        switch (kind) {
            case INPUT:
                return cause.getMessage();
            case MEMORY:
                return "too large for the memory Java has; " + memoryHint + ".";
            default:
                return "internal error, a bug in Rigid Parts (" + cause + ")";
        }
    }

    /** The stack trace, as a report needs it. */
    public String trace() {
        StringWriter w = new StringWriter();
        cause.printStackTrace(new PrintWriter(w));
        return w.toString();
    }

    /** The file {@link #write} writes into {@code dir} for {@code stem}. */
    public static File file(File dir, String stem) {
        return new File(dir, stem + "-error.txt");
    }

    /**
     * Writes {@code <stem>-error.txt} into {@code dir} (made if missing): the
     * input, the versions, the options, the sentence and, but for bad input,
     * the trace: all a bug report needs beside the input file itself.
     */
    public File write(File dir, String stem, String input, String options) throws IOException {
        if (!dir.isDirectory() && !dir.mkdirs()) {
            throw new IOException("cannot create the folder " + dir);
        }
        File f = file(dir, stem);
        String text = "Rigid Parts " + version() + " failed on " + input + "\n"
                + "Java " + System.getProperty("java.version") + " on " + System.getProperty("os.name") + " "
                + System.getProperty("os.arch") + "\n"
                + "Options: " + options + "\n\n" + sentence("more memory is needed") + "\n\n"
                + (kind == Kind.INPUT ? "" : trace());
        Files.write(f.toPath(), text.getBytes(StandardCharsets.UTF_8));
        return f;
    }

    private static String version() {
        String v = FailureReport.class.getPackage() == null ? null
                : FailureReport.class.getPackage().getImplementationVersion();
        return v == null ? "(development build)" : v;
    }
}
