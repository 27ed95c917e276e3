#pragma once
// What the rigid view costs a walking visitor (docs/method.md "The rigid view"): it draws the scene as it is, so the
// folding reaches the visitor as motion instead of as a bent frame. Two figures per walk:
//   crab       the angle between where the view looks in the virtual scene and where the visitor walks in it: a
//              straight physical walk seen moving sideways (0 where the folding is rigid around the visitor);
//   view turn  degrees the view turns per physical metre walked beyond what the head turns (a curvature gain):
//              the folding's bends. Steinicke et al. 2010 found a circle of 22 m radius undetected: 2.6 deg/m.
#include <vector>

#include "foldvr/core/redirection/walkthrough.h"

namespace foldvr {

class BezierMap;
class NavMesh;

// Steinicke et al. 2010: walking a circle of 22 m radius is not noticed, i.e. up to 180 / (pi 22) deg per metre.
inline constexpr double kUndetectedViewTurnDegreesPerMetre = 2.6;

struct ViewMotionSummary {
    double crabMedian = 0.0, crabP90 = 0.0, crabWorst = 0.0;  // degrees, over the walk's frames
    double turnMedian = 0.0, turnP90 = 0.0;                   // deg/m, over each metre of physical walking
    double turnUndetectedFraction = 0.0;                      // of those metres, at most the threshold
};

// `viewYawDegrees[i]`: where frame i's view looks (RigidView::viewYawDegrees at its pose). Frames closer than a
// metre of physical walking to the walk's end give no turn figure; a walk shorter than a metre gives 0 turns.
ViewMotionSummary summariseViewMotion(const std::vector<WalkFrame>& frames, const std::vector<double>& viewYawDegrees);
// The same for the rigid view of `map` (RigidView::viewYawDegrees at each frame's physical pose).
ViewMotionSummary rigidViewMotion(const NavMesh& navmesh, const BezierMap& map, const std::vector<WalkFrame>& frames);

}  // namespace foldvr
