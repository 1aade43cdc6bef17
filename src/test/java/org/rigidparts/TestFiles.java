package org.rigidparts;

import java.io.File;

/** Where the tests find the committed test data and the optional shared thesis data. */
public final class TestFiles {
    private TestFiles() {
    }

    public static File testData() {
        return new File("test-data");
    }

    /** {@code ../shared/thesis-data}, which only the developers' and CI machines have. */
    public static File thesisData() {
        String shared = System.getProperty("rigidparts.shared", "../shared");
        return new File(shared, "thesis-data");
    }
}
