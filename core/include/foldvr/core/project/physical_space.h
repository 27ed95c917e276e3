#pragma once
// The physical space P: a rectangle in the XZ plane (the tracked room), docs/pipeline.md "Inputs".
#include <array>
#include <string>

#include <glm/vec2.hpp>

namespace foldvr {

struct PhysicalSpace {
    double width = 4.0;            // metres, along the rectangle's local x axis (> 0)
    double depth = 4.0;            // metres, along its local z axis (> 0)
    glm::dvec2 centre{0.0, 0.0};   // top-view (x, z) of its centre, metres
    double rotationDegrees = 0.0;  // counter-clockwise seen from +Y, about the centre

    // Top view point -> rectangle-local coordinates (origin at the centre, axes along width and depth).
    glm::dvec2 toLocal(glm::dvec2 p) const;
    glm::dvec2 fromLocal(glm::dvec2 local) const;
    bool contains(glm::dvec2 p, double margin = 0.0) const;  // margin > 0 shrinks the rectangle
    // Distance from p to the rectangle (0 inside) and the closest point of the rectangle to p.
    double distanceOutside(glm::dvec2 p) const;
    glm::dvec2 closestPoint(glm::dvec2 p) const;
    std::array<glm::dvec2, 4> corners() const;  // counter-clockwise seen from +Y
    double area() const { return width * depth; }
};

// Parses "WxD" in metres ("4x4", "3.5x6"); throws InputError("", ...) on a malformed or non-positive size.
PhysicalSpace parseSpaceSize(const std::string& text);

}  // namespace foldvr
