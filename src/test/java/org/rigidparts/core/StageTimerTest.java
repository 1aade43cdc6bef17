package org.rigidparts.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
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

    @Test
    void aDeadlineThatPassedMarksTheRunAndItsSideTimersSeeIt() throws InterruptedException {
        StageTimer none = new StageTimer(ProgressListener.NONE, Deadline.in(0));
        assertFalse(none.outOfTime());
        assertFalse(none.deadline().reached());

        StageTimer timer = new StageTimer(ProgressListener.NONE, Deadline.in(1e-6));
        Thread.sleep(2);
        assertFalse(timer.deadline().reached(), "nothing was left out before anyone asked");
        StageTimer beside = timer.beside();
        assertTrue(beside.outOfTime());
        assertTrue(timer.deadline().reached(), "a side job's stop counts for the run");
        assertTrue(timer.outOfTime());
    }

    @Test
    void aSideTimerKeepsTheCancelFlagButReportsNoProgress() {
        Recorder r = new Recorder();
        StageTimer beside = new StageTimer(r).beside();
        beside.begin("side", 0.5);
        assertTrue(r.stages.isEmpty(), r.stages.toString());
        r.cancelled = true;
        assertThrows(CancelledException.class, () -> beside.begin("again", 0.6));
    }

    @Test
    void aTimeLimitMustBeZeroOrMoreSeconds() {
        assertThrows(IllegalArgumentException.class, () -> Deadline.in(-1));
        assertThrows(IllegalArgumentException.class, () -> Deadline.in(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> SegmentationOptions.builder().timeLimitSeconds(-2));
    }
}
