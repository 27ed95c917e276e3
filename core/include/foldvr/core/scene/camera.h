#pragma once
// Cameras in world space (metres, Y up). Conventions (docs/architecture.md "Conventions"):
//  - yaw is about +Y, counter-clockwise seen from above; yaw 0 looks along -Z, yaw 90 along -X;
//  - pitch is positive looking up; field of view is vertical;
//  - the top view looks down -Y with +X to the right of the image and +Z toward its bottom.
#include <array>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace foldvr {

struct ViewTransform {
    glm::dmat4 view{1.0};
    glm::dmat4 projection{1.0};
};

struct PerspectiveCamera {
    glm::dvec3 eye{0.0};
    double yawDegrees = 0.0;
    double pitchDegrees = 0.0;
    double fovYDegrees = 90.0;
    double nearPlane = 0.05;   // metres
    double farPlane = 1000.0;  // metres

    glm::dvec3 forward() const;
    ViewTransform transform(double aspect) const;
};

// The camera that shows `guard` pixels more on every side of a frame `height` pixels high at the same focal length
// (a wider field of view), so that its render of (width + 2 guard) x (height + 2 guard) pixels has the frame's own
// render inside that band.
PerspectiveCamera withGuardBand(PerspectiveCamera camera, int height, int guard);

// Orthographic view from above over the rectangle centre +- size/2 (top-view x, z), seeing heights in [lowY, highY].
struct TopViewCamera {
    glm::dvec2 centre{0.0};
    glm::dvec2 size{10.0, 10.0};  // metres along x and z
    double lowY = -1000.0;
    double highY = 1000.0;

    ViewTransform transform() const;
};

// The six faces of a cube map at `eye` in OpenGL's order (+X, -X, +Y, -Y, +Z, -Z) with its up vectors,
// 90 degree field of view, square.
std::array<ViewTransform, 6> cubeMapFaces(glm::dvec3 eye, double nearPlane, double farPlane);

}  // namespace foldvr
