#pragma once
// Every tunable of the pipeline, grouped by stage (docs/pipeline.md). Each field states its default, unit and limits;
// parameter_fields.h lists them once for the project file, the editor's parameter panel and the validation.
#include <vector>

#include "foldvr/runtime/render_parameters.h"  // RenderParameters: the runtime reads them too

namespace foldvr {

// Step 1: the visual feature map (Alg. 1).
struct BakeParameters {
    double atlasTexelsPerMetre = 10.0;  // texels per metre of surface [1, 200]; at least one texel per triangle
    double viewpointSpacing = 1.0;      // metres between viewpoints on the navigation mesh grid [0.1, 20]
    double eyeHeight = kDefaultEyeHeight;             // metres above the floor [0.1, 3]
    int viewResolution = 256;           // pixels per cube face side [32, 2048]
    // f_v = (w1 S + w2)(w3 E + w4 L + w5 C) + w6 g (paper Eq. 1; docs/pipeline.md "Step 1" defaults), each [0, 10]
    double salienceWeight = 0.6;  // w1, of the salience S
    double salienceOffset = 0.4;  // w2, added to w1 S
    double edgeWeight = 0.7;      // w3, of the edges E
    double lineWeight = 0.4;      // w4, of the lines L
    double cornerWeight = 0.4;    // w5, of the right-angle corners C
    double detailWeight = 0.4;    // w6, of the geometric detail g
    double detailPercentile = 95.0;     // g is divided by this percentile, then clamped to [0, 1] [50, 100]
    double occlusionEpsilon = 0.02;     // relative depth difference still counted as visible [0.001, 0.5]
    double cannyLow = 50.0;             // Canny hysteresis thresholds on the 8-bit grey image [0, 1000]
    double cannyHigh = 150.0;
    double depthCannyLow = 20.0;        // ... on the depth image scaled to 8 bit by its 1/depth [0, 1000]
    double depthCannyHigh = 60.0;
    double houghThreshold = 40.0;       // accumulator votes for a line [1, 1000]
    double houghMinLineLength = 20.0;   // pixels [1, 2048]
    double houghMaxLineGap = 4.0;       // pixels [0, 2048]
    double cornerToleranceDegrees = 15.0;  // |angle in 3D - 90| below this marks a corner [0, 45]
    double blurSigma = 1.0;             // texels, for the chart-respecting 5x5 Gaussian [0.1, 5]
};

// Step 2: the mass-spring folding (Alg. 2).
struct FoldParameters {
    double sensitivityExponent = 1.0;  // a, in the bending force F = dtheta k 2^(L a) [0, 4]
    double boundaryGain = 4.0;        // boundary force per metre outside P, relative to k [0.01, 1000]
    double tolerance = 1e-4;          // equilibrium when every force per unit k is below this, N [1e-9, 1]
    int maxIterations = 20000;        // Newton steps [1, 10^7]
    int sensitivityResolution = 64;   // cube-map face size for S_i [8, 1024]
    // Fold with the isometric method, which keeps walking lengths on path networks (docs/method.md "Which folding
    // keeps walking length"), instead of the paper's mass-spring system. On for projects of paths (`new --paths`).
    bool keepWalkingLength = false;
    // The isometric folding's weight on lengths along the middle walk (docs/method.md "Which folding keeps walking
    // length"): 2 makes the length along a visitor's direction count as much as the whole isometry. [0, 100]
    double walkingWeight = 2.0;
    // The folding that keeps walking length (keepWalkingLength) keeps every spring pair's angle change under this
    // (degrees; 0: no limit): the crumple
    // angle of the walking figures (EvaluationParameters::crumpleAngleDegrees), so no pair crumples (docs/method.md
    // "Which folding keeps walking length"). [0, 179]
    double maxPairAngleChangeDegrees = 90.0;
    // The same folding's bending resistance on those pairs, weighted by 2^(a L) of the pair's centre as the paper's
    // Eq. 5 weights its bending force: a pair turned by 45 degrees at level 0 costs this times a mean triangle's w A
    // (docs/method.md "Which folding keeps walking length"). [0, 100]; 0: no bending term.
    double bendingWeight = 0.1;
    // The same folding's resistance to creases (docs/method.md "Creases"): a spring pair turned by more than
    // creaseAngleDegrees costs creaseWeight times a mean triangle's w A per (excess / that angle)^2. A pair's springs
    // span about a quad edge h, so a bend of radius r turns it by h / r: 0.5 rad (28.65 degrees) is a bend of radius
    // 2 h, half the width of a path four quads across (as `navmesh --paths` splits 1.5 m paths for a 4 m room), whose
    // inner edge would fold onto itself. Weight [0, 100], 0: none; angle [1, 179].
    double creaseWeight = 1.0;
    double creaseAngleDegrees = 28.65;
};

// The folding that keeps walking length with its walking term on is solved from several starts, the one that walks
// best kept (docs/method.md "Several starts"); SAM's energy alone (the isometric baseline) and the mass-spring fold
// once.
inline bool foldsFromSeveralStarts(const FoldParameters& fold) { return fold.keepWalkingLength && fold.walkingWeight > 0.0; }
// The folding that keeps walking length (its walking term or its pair limit on) maps through a net without kinks
// (docs/method.md "A map without kinks"); SAM's energy alone, the isometric baseline, keeps its quads bilinear.
inline bool mapsThroughSmoothNet(const FoldParameters& fold) {
    return fold.keepWalkingLength && (fold.walkingWeight > 0.0 || fold.maxPairAngleChangeDegrees > 0.0);
}


// Walkthroughs.
struct WalkParameters {
    double speed = 1.2;          // metres per second [0.1, 10]
    double frameRate = 30.0;     // frames per second of a walkthrough [1, 240]
};

// Evaluation thresholds (docs/pipeline.md "Metrics").
struct EvaluationParameters {
    double gainLow = 0.86;             // translation-gain detection thresholds, Steinicke et al. 2010
    double gainHigh = 1.26;
    double crumpleAngleDegrees = 90.0; // a spring pair turned by more than this is crumpled [1, 180]
};

}  // namespace foldvr
