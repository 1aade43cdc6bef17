package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class StageTimerTest {
    private static final class Recorder implements ProgressListener {
        final List<String> stages = new ArrayList<>();
        final List<Double> fractions = new ArrayList<>();
        boolean cancelled;

        @Override
        public void progress(String stage, double fraction) {
            stages.add(stage);
            fractions.add(fraction);
        }

        @Override
        public boolean isCancelled() {
            return cancelled;
        }
    }

    @Test
    void progressNeverRunsBackButNamesEveryStage() {
        Recorder r = new Recorder();
        StageTimer t = new StageTimer(r);
        t.begin("Matching", 0.3);
        t.begin("Fusing", 0.9);
        t.begin("Matching", 0.3); // a second search on the same thread
        t.begin("Polish", 0.97);
        assertEquals(java.util.Arrays.asList("Matching", "Fusing", "Matching", "Polish"), r.stages);
        assertEquals(java.util.Arrays.asList(0.3, 0.9, 0.9, 0.97), r.fractions);
        assertTrue(t.millis().containsKey("Fusing"));
        assertEquals(3, t.millis().size());
    }

    @Test
    void cancelStopsAtTheNextStage() {
        Recorder r = new Recorder();
        StageTimer t = new StageTimer(r);
        t.begin("Matching", 0.3);
        r.cancelled = true;
        assertThrows(CancelledException.class, () -> t.begin("RANSAC", 0.4));
    }
}
