package org.rigidparts.feature;

import java.util.Arrays;
import java.util.function.BiFunction;
import java.util.function.ToDoubleFunction;

/**
 * Removal of parts the energy does not pay for (our addition). The
 * refinement only moves points between parts and merges parts that move
 * alike, so a piece of hull that some motion happened to fit can stay a
 * part of its own, e.g. where contact hides the hull in one pose and the
 * piece's points find a similar stretch of curve elsewhere. Each part
 * smaller than the median part is tried without, the smallest first; a
 * removal stays when the segmentation refined without that part ends at a
 * lower energy.
 */
final class PartPruning {
    /** Rounds of removal at most; each removes one part. */
    static final int ROUNDS = 4;

    private PartPruning() {
    }

    /**
     * @param found the segmentation to prune
     * @param labels1 its pose-1 labels, 1..parts
     * @param parts its part count
     * @param energy the energy of a segmentation, lower is better
     * @param without the segmentation without the flagged parts (index 0 unused), refined
     * @param <S> a segmentation, with whatever it carries besides its labels
     */
    static <S> S pruned(S found, java.util.function.Function<S, int[]> labels1,
            java.util.function.ToIntFunction<S> parts, ToDoubleFunction<S> energy,
            BiFunction<S, boolean[], S> without) {
        S best = found;
        for (int round = 0; round < ROUNDS; round++) {
            int count = parts.applyAsInt(best);
            if (count < 2) {
                break;
            }
            int[] size = new int[count + 1];
            for (int l : labels1.apply(best)) {
                size[l]++;
            }
            int[] sorted = Arrays.copyOfRange(size, 1, count + 1);
            Arrays.sort(sorted);
            int median = sorted[sorted.length / 2];
            Integer[] order = new Integer[count];
            for (int k = 1; k <= count; k++) {
                order[k - 1] = k;
            }
            Arrays.sort(order, (a, b) -> size[a] != size[b] ? Integer.compare(size[a], size[b])
                    : Integer.compare(a, b));
            S better = null;
            for (int k : order) {
                if (size[k] >= median) {
                    break;
                }
                boolean[] drop = new boolean[count + 1];
                drop[k] = true;
                S candidate = without.apply(best, drop);
                if (energy.applyAsDouble(candidate) < energy.applyAsDouble(best)) {
                    better = candidate;
                    break;
                }
            }
            if (better == null) {
                break;
            }
            best = better;
        }
        return best;
    }
}
