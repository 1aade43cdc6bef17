package org.rigidparts.linear;

import java.util.ArrayList;
import java.util.List;

/** Merges adjacent leaves of the cluster tree into rigid parts (thesis Algorithm 3.3). */
final class SubclusterMerger {
    private SubclusterMerger() {
    }

    static List<ClusterPair> merge(List<ClusterPair> leaves, ClusterMatcher matcher) {
        List<ClusterPair> parts = new ArrayList<>();
        if (leaves.isEmpty()) {
            return parts;
        }
        ClusterPair current = leaves.get(0);
        for (int i = 1; i < leaves.size(); i++) {
            ClusterPair merged = current.mergedWith(leaves.get(i));
            if (matcher.match(merged)) {
                current = merged;
            } else {
                parts.add(current);
                current = leaves.get(i);
            }
        }
        // Algorithm 3.3 line 18 appends (m1, m2), the last attempted merge, even when it
        // failed to match; the part still open is meant.
        parts.add(current);
        return parts;
    }
}
