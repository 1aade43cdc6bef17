package org.rigidparts.core;

/**
 * Bad input that the user can fix: the message is one plain sentence meant
 * to be shown as it is, without a stack trace.
 */
public final class InputException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public InputException(String message) {
        super(message);
    }
}
