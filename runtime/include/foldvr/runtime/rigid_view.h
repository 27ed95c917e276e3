#pragma once
// The rigid view (docs/method.md "The rigid view"): the visitor is tracked through the folding as always (tracker.h),
// but instead of drawing the scene mapped into P, the engine draws the scene as it is, from a virtual camera: at
// the tracked virtual position, turned from the physical head yaw by the rotation the folding has around the user
// along the way they walk (walking_direction.h).
// What the visitor sees is then the conventional frame (no holes, tears or other folds); the folding's bends reach
// them as a turn of the view while they walk (a curvature gain), which core's view_motion.h measures.
// Runtime library (glm and std only); immutable after construction, so it may be read from many threads.
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/quad_mesh.h"
#include "foldvr/runtime/walking_direction.h"

namespace foldvr {

class RigidView {
public:
    // Keeps its own copy of the map (a LoadedPackage that holds one may be moved).
    RigidView(const QuadMesh& mesh, const BezierMap& map);

    // The rotation (radians, counter-clockwise in (x, z) coordinates, the RigidFrame convention) that best takes the
    // virtual surroundings of `virtualPosition` (in `quad`) onto their folded image: 2D Procrustes over points of a
    // disc of radius() around the user, each mapped by the folding (from the user's quad: BezierMap::mapFrom) and
    // weighted by (1 - (d / r)^2)^2 with d its distance from the user. The map is continuous and the points move
    // with the user, so the rotation varies continuously with the user's position, also where the folding kinks
    // along a quad edge (docs/method.md "The rigid view", "Fitted to the map").
    double rotationRadians(int quad, glm::dvec2 virtualPosition) const;
    // The rotation that takes a virtual walking direction onto the physical direction it is walked in: the same
    // points and weights, their weighted linear fit (folded = A virtual), from `virtualDirection` to its image under
    // A, so that a visitor walking that way sees the scene move toward the middle of the view. Where the folding
    // shears or compresses across the walk, Procrustes' rotation leaves the view turned off the walking direction by
    // up to the shear (docs/method.md "The rigid view", walking direction). rotationRadians where the fit is singular.
    double walkingRotationRadians(int quad, glm::dvec2 virtualPosition, glm::dvec2 virtualDirection) const;
    // The virtual camera's yaw for a physical head yaw (camera.h convention, degrees): the physical heading turned
    // back by the rotation of `walking` (walking_direction.h): walkingRotationRadians along its direction, blended
    // from rotationRadians by its confidence (a memory nothing has started gets rotationRadians). The head's
    // turns reach the view one for one; a turn of the walking direction turns it by the difference the folding's
    // shear makes between the two directions.
    double viewYawDegrees(int quad, glm::dvec2 virtualPosition, double physicalYawDegrees, const WalkingDirection& walking) const;
    // The same without a walking direction: rotationRadians.
    double viewYawDegrees(int quad, glm::dvec2 virtualPosition, double physicalYawDegrees) const;

    // Metres: the disc's radius, the median quad edge of M (its median diagonal / sqrt 2). A quad is the scale at
    // which the folding is resolved: a disc across about two quads spreads a kink at a quad edge over a quad's walk
    // either side; a smaller one follows each quad's own frame more closely (docs/method.md "Fitted to the map").
    double radius() const { return radius_; }

    // The fit points' weighted moments about their weighted centroids: cross[i][j] = sum w b_i a_j (b folded, a
    // virtual), spread[i][j] = sum w a_i a_j (row-major 2x2), and Procrustes' sums of w (a x b) and w (a . b), summed
    // point by point (an unturned folding gives 0 to rounding). Both rotations read them.
    struct Moments {
        double cross[2][2] = {{0, 0}, {0, 0}}, spread[2][2] = {{0, 0}, {0, 0}};
        double sumCross = 0.0, sumDot = 0.0;
    };

private:
    struct FitPoint {
        glm::dvec2 virtualPoint, foldedPoint;
        double weight;
    };
    Moments moments(int quad, glm::dvec2 u) const;

    BezierMap map_;
    double radius_ = 1.0;
};

}  // namespace foldvr
