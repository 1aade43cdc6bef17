package org.rigidparts.cli;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/** A small command-line parser: "--key value" options, "--flag" switches, and positional arguments. */
final class Args {
    final Map<String, String> options = new LinkedHashMap<>();
    final List<String> flags = new ArrayList<>();
    final List<String> positional = new ArrayList<>();

    static Args parse(String[] argv, int from, Set<String> valued, Set<String> switches) {
        Args a = new Args();
        for (int i = from; i < argv.length; i++) {
            String s = argv[i];
            if (s.startsWith("--")) {
                String key = s.substring(2);
                String value = null;
                int eq = key.indexOf('=');
                if (eq >= 0) {
                    value = key.substring(eq + 1);
                    key = key.substring(0, eq);
                }
                if (valued.contains(key)) {
                    if (value == null) {
                        if (i + 1 >= argv.length) {
                            throw new UsageException("--" + key + " needs a value.");
                        }
                        value = argv[++i];
                    }
                    a.options.put(key, value);
                } else if (switches.contains(key) && value == null) {
                    a.flags.add(key);
                } else {
                    throw new UsageException("Unknown option --" + key + ".");
                }
            } else {
                a.positional.add(s);
            }
        }
        return a;
    }

    String get(String key, String fallback) {
        return options.getOrDefault(key, fallback);
    }

    boolean has(String flag) {
        return flags.contains(flag);
    }

    long getLong(String key, long fallback) {
        String v = options.get(key);
        if (v == null) {
            return fallback;
        }
        try {
            return Long.parseLong(v);
        } catch (NumberFormatException e) {
            throw new UsageException("--" + key + " must be a whole number, not \"" + v + "\".");
        }
    }

    /** Wrong use of the command line; exit code 2. */
    static final class UsageException extends RuntimeException {
        private static final long serialVersionUID = 1L;

        UsageException(String message) {
            super(message);
        }
    }
}
