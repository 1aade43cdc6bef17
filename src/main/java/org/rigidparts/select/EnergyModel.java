package org.rigidparts.select;

import org.rigidparts.core.CurveDistance;
import org.rigidparts.core.Deadline;
import org.rigidparts.core.PointSet;
import org.rigidparts.core.PreparedPair;
import org.rigidparts.core.SegmentationOptions;

/**
 * The energy of one pair, built once from the cleaned and thinned points:
 * the data term, the Potts graph, the label cost and the kinematic term,
 * with every weight derived as docs/energy.md says. The method minimises it
 * ({@link EnergySegmentation}); {@link EnergyAudit} prices given labellings
 * with it.
 */
final class EnergyModel {
    final PreparedPair prep;
    final PointSet pose1;
    final PointSet pose2;
    final double resolution;
    final double scale;
    final MotionEnergy data;
    final NeighbourGraph graph;
    final NeighbourGraph nearby;
    final int minPart1;
    final int minPart2;
    final double labelCost;
    final Kinematics kinematics;
    final Pieces pieces;

    EnergyModel(PointSet input1, PointSet input2, SegmentationOptions options) {
        prep = PreparedPair.prepare(input1, input2, options).centred().thinned(options.workingPoints());
        resolution = prep.resolution();
        scale = prep.scale();
        pose1 = prep.object(1);
        pose2 = prep.object(2);
        double r = resolution, reach = CurveDistance.REACH_SPACINGS * r;
        CurveDistance c1 = new CurveDistance(pose1, reach), c2 = new CurveDistance(pose2, reach);
        double sigma = Math.max(EnergySegmentation.SIGMA_FLOOR,
                EnergySegmentation.SIGMA_PER_ROUGHNESS * Math.max(c1.roughness(), c2.roughness()));
        data = new MotionEnergy(c1, c2, sigma);
        graph = NeighbourGraph.of(pose1, pose2, EnergySegmentation.NEIGHBOURS, EnergySegmentation.NEIGHBOUR_REACH * r,
                EnergySegmentation.POTTS);
        minPart1 = options.minPartPoints(pose1.size());
        minPart2 = options.minPartPoints(pose2.size());
        nearby = NeighbourGraph.of(pose1, pose2, EnergySegmentation.NEARBY, options.featureRadius(r, scale), 1);
        labelCost = EnergySegmentation.LABEL_COST_SHARE * (minPart1 + minPart2);
        // a joint may sit anywhere across the limb the two parts share: a limb's width of slack,
        // and a broken joint costs what a part does
        kinematics = new Kinematics(data, graph, options.featureRadius(r, scale), labelCost);
        pieces = new Pieces(pose1, pose2, options.featureRadius(r, scale), minPart1, minPart2);
    }

    MotionSelection selection(Deadline deadline) {
        return new MotionSelection(data, graph, nearby, labelCost, minPart1, minPart2, deadline, kinematics, pieces);
    }
}
