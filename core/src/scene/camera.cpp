#include "foldvr/core/scene/camera.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace foldvr {

glm::dvec3 PerspectiveCamera::forward() const {
    const double yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
    return {-std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

ViewTransform PerspectiveCamera::transform(double aspect) const {
    ViewTransform t;
    // Build the view from yaw and pitch rotations rather than lookAt, so looking straight up or down stays defined.
    glm::dmat4 rotation = glm::rotate(glm::dmat4(1.0), glm::radians(-pitchDegrees), glm::dvec3(1, 0, 0)) *
                          glm::rotate(glm::dmat4(1.0), glm::radians(-yawDegrees), glm::dvec3(0, 1, 0));
    t.view = rotation * glm::translate(glm::dmat4(1.0), -eye);
    t.projection = glm::perspective(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
    return t;
}

PerspectiveCamera withGuardBand(PerspectiveCamera camera, int height, int guard) {
    if (guard == 0 || height <= 0) return camera;
    const double halfTan = std::tan(0.5 * glm::radians(camera.fovYDegrees)) * double(height + 2 * guard) / double(height);
    camera.fovYDegrees = glm::degrees(2.0 * std::atan(halfTan));
    return camera;
}

ViewTransform TopViewCamera::transform() const {
    ViewTransform t;
    const glm::dvec3 eye(centre.x, highY, centre.y);
    t.view = glm::lookAt(eye, eye - glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1));
    t.projection = glm::ortho(-size.x / 2, size.x / 2, -size.y / 2, size.y / 2, 0.0, highY - lowY);
    return t;
}

std::array<ViewTransform, 6> cubeMapFaces(glm::dvec3 eye, double nearPlane, double farPlane) {
    // OpenGL's cube-map face orientation (spec table 8.19): direction and up vector of each face.
    static const glm::dvec3 kDirection[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const glm::dvec3 kUp[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    std::array<ViewTransform, 6> faces;
    for (int f = 0; f < 6; ++f) {
        faces[f].view = glm::lookAt(eye, eye + kDirection[f], kUp[f]);
        faces[f].projection = glm::perspective(glm::radians(90.0), 1.0, nearPlane, farPlane);
    }
    return faces;
}

}  // namespace foldvr
