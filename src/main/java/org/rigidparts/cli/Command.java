package org.rigidparts.cli;

import java.io.PrintStream;

/** One subcommand of the runnable jar, writing to the given streams. */
abstract class Command {
    final PrintStream out;
    final PrintStream err;

    Command(PrintStream out, PrintStream err) {
        this.out = out;
        this.err = err;
    }

    /** Runs with the whole argument list (argv[0] is the command's name); returns the exit status. */
    final int run(String[] argv) {
        if (Main.wantsHelp(argv)) {
            out.println(Main.USAGE);
            return 0;
        }
        return execute(argv);
    }

    abstract int execute(String[] argv);
}
