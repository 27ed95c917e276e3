#pragma once
// One list of every parameter with its file key, limits, unit and a one-line help text. The project file reader
// and writer, the range validation and the editor's parameter panel all walk these lists, so a new parameter is
// added in exactly two places: its struct (parameters.h) and here.
#include "foldvr/core/project/parameters.h"

namespace foldvr {

struct FieldInfo {
    const char* key;   // JSON key in the project file
    double min, max;   // inclusive limits (for lists: of each element)
    const char* unit;  // "" when unitless
    const char* help;
    // Added after the first project files were written: a file without it keeps the default (read as it was).
    bool optional = false;
    // The key it had before it was renamed (the paper's symbol), still read from older files with a migration note.
    const char* legacyKey = nullptr;
};

// visitor(const FieldInfo&, T& value) with T one of double, int, bool.
template <class Visitor> void visitFields(BakeParameters& p, Visitor&& v) {
    v(FieldInfo{"atlas_texels_per_metre", 1, 200, "texels/m", "atlas density on the scene's surfaces"}, p.atlasTexelsPerMetre);
    v(FieldInfo{"viewpoint_spacing", 0.1, 20, "m", "grid spacing of the viewpoints over the navigation mesh"}, p.viewpointSpacing);
    v(FieldInfo{"eye_height", 0.1, 3, "m", "viewpoint height above the floor"}, p.eyeHeight);
    v(FieldInfo{"view_resolution", 32, 2048, "px", "side of each cube face rendered per viewpoint"}, p.viewResolution);
    v(FieldInfo{"salience_weight", 0, 10, "", "w1, weight of salience S", false, "w1"}, p.salienceWeight);
    v(FieldInfo{"salience_offset", 0, 10, "", "w2, salience offset: f_v = (w1 S + w2)(...)", false, "w2"}, p.salienceOffset);
    v(FieldInfo{"edge_weight", 0, 10, "", "w3, weight of edges E", false, "w3"}, p.edgeWeight);
    v(FieldInfo{"line_weight", 0, 10, "", "w4, weight of lines L", false, "w4"}, p.lineWeight);
    v(FieldInfo{"corner_weight", 0, 10, "", "w5, weight of right-angle corners C", false, "w5"}, p.cornerWeight);
    v(FieldInfo{"detail_weight", 0, 10, "", "w6, weight of geometric detail g", false, "w6"}, p.detailWeight);
    v(FieldInfo{"detail_percentile", 50, 100, "%", "g is divided by this percentile and clamped to [0, 1]"}, p.detailPercentile);
    v(FieldInfo{"occlusion_epsilon", 0.001, 0.5, "", "relative depth tolerance of the visibility test"}, p.occlusionEpsilon);
    v(FieldInfo{"canny_low", 0, 1000, "", "Canny low threshold on the grey colour image"}, p.cannyLow);
    v(FieldInfo{"canny_high", 0, 1000, "", "Canny high threshold on the grey colour image"}, p.cannyHigh);
    v(FieldInfo{"depth_canny_low", 0, 1000, "", "Canny low threshold on the depth image"}, p.depthCannyLow);
    v(FieldInfo{"depth_canny_high", 0, 1000, "", "Canny high threshold on the depth image"}, p.depthCannyHigh);
    v(FieldInfo{"hough_threshold", 1, 1000, "votes", "probabilistic Hough accumulator threshold"}, p.houghThreshold);
    v(FieldInfo{"hough_min_line_length", 1, 2048, "px", "shortest line kept"}, p.houghMinLineLength);
    v(FieldInfo{"hough_max_line_gap", 0, 2048, "px", "largest gap bridged within a line"}, p.houghMaxLineGap);
    v(FieldInfo{"corner_tolerance_degrees", 0, 45, "deg", "tolerance around 90 degrees for corners, in 3D"}, p.cornerToleranceDegrees);
    v(FieldInfo{"blur_sigma", 0.1, 5, "texels", "sigma of the chart-respecting 5x5 Gaussian"}, p.blurSigma);
}

template <class Visitor> void visitFields(FoldParameters& p, Visitor&& v) {
    v(FieldInfo{"sensitivity_exponent", 0, 4, "", "a, sensitivity exponent in the bending force F = dtheta k 2^(L a)", false, "a"},
      p.sensitivityExponent);
    v(FieldInfo{"boundary_gain", 0.01, 1000, "1/m", "boundary force per metre outside P, relative to k"}, p.boundaryGain);
    v(FieldInfo{"tolerance", 1e-9, 1, "N", "equilibrium threshold on every force, per unit stiffness"}, p.tolerance);
    v(FieldInfo{"max_iterations", 1, 1e7, "", "Newton step limit"}, p.maxIterations);
    v(FieldInfo{"sensitivity_resolution", 8, 1024, "px", "cube-map face size for the sensitivity S_i"}, p.sensitivityResolution);
    v(FieldInfo{"keep_walking_length", 0, 1, "", "fold isometrically, keeping walking lengths (path networks); off: the paper's mass-spring", true},
      p.keepWalkingLength);
    v(FieldInfo{"walking_weight", 0, 100, "", "isometric folding: weight of lengths along the middle walk; 0 off", true},
      p.walkingWeight);
    v(FieldInfo{"max_pair_angle_change", 0, 179, "deg", "walking-length folding: no spring pair turns by more than this; 0 no limit", true},
      p.maxPairAngleChangeDegrees);
    v(FieldInfo{"bending_weight", 0, 100, "", "walking-length folding: bending resistance of spring pairs, x 2^(a L); 0 off", true},
      p.bendingWeight);
    v(FieldInfo{"crease_weight", 0, 100, "", "walking-length folding: resistance of spring pairs to turns past the crease angle; 0 off", true},
      p.creaseWeight);
    v(FieldInfo{"crease_angle", 1, 179, "deg", "walking-length folding: spring pairs turn freely up to this", true}, p.creaseAngleDegrees);
}

template <class Visitor> void visitFields(RenderParameters& p, Visitor&& v) {
    v(FieldInfo{"r_min", 0, 10, "", "feature intensity mapped to 0"}, p.rMin);
    v(FieldInfo{"r_max", 0, 10, "", "feature intensity mapped to 1"}, p.rMax);
    v(FieldInfo{"s_max", 1, 10, "", "maximum scaling factor (Eq. 6)"}, p.sMax);
    v(FieldInfo{"epsilon", 0.001, 1, "m", "distance of q from p_max"}, p.epsilon);
    v(FieldInfo{"local_max_window", 0.05, 10, "m", "side of the local-maximum window in TB"}, p.localMaxWindow);
    v(FieldInfo{"feature_buffer_texels_per_metre", 1, 200, "texels/m", "resolution of the top-view buffer TB"}, p.featureBufferTexelsPerMetre);
    v(FieldInfo{"geodesic_radius", 0.5, 1000, "m", "faces within this distance along M are drawn"}, p.geodesicRadius);
    v(FieldInfo{"refinement", 0, 1, "", "apply the local detail-preserving step"}, p.refinement);
    v(FieldInfo{"field_of_view", 10, 170, "deg", "vertical field of view of rendered frames"}, p.fieldOfViewDegrees);
    v(FieldInfo{"fog_distance", 0, 100, "m", "faces fade to the fog colour over this many metres before the geodesic radius (0: off)", true},
      p.fogDistance);
    v(FieldInfo{"fog_grey", 0, 1, "", "grey level of the fog colour (and of the background behind it)", true}, p.fogGrey);
    v(FieldInfo{"occlusion_along_mesh", 0, 1, "", "a pixel shows the face nearest by the farther of eye distance and distance along M", true},
      p.occlusionAlongMesh);
    v(FieldInfo{"shown_faces_only", 0, 1, "", "draw only the faces the conventional frame shows (one extra face-id pass)", true},
      p.shownFacesOnly);
    v(FieldInfo{"homes_per_frame", 0, 1, "", "draw a face near several paths from the one nearest the user along M (else its nearest in the plan)", true},
      p.homesPerFrame);
    v(FieldInfo{"rigid_view", 0, 1, "", "draw the scene unmapped from the tracked virtual pose, turned by the folding around the user (else mapped into P)", true},
      p.rigidView);
}

template <class Visitor> void visitFields(WalkParameters& p, Visitor&& v) {
    v(FieldInfo{"speed", 0.1, 10, "m/s", "walking speed of walkthroughs"}, p.speed);
    v(FieldInfo{"frame_rate", 1, 240, "fps", "frames per second of walkthroughs"}, p.frameRate);
}

template <class Visitor> void visitFields(EvaluationParameters& p, Visitor&& v) {
    v(FieldInfo{"gain_low", 0.01, 1, "", "lower translation-gain detection threshold"}, p.gainLow);
    v(FieldInfo{"gain_high", 1, 10, "", "upper translation-gain detection threshold"}, p.gainHigh);
    v(FieldInfo{"crumple_angle_degrees", 1, 180, "deg", "spring pairs turned by more than this are crumpled"}, p.crumpleAngleDegrees);
}

}  // namespace foldvr
