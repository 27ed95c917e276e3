#include "foldvr/core/project/physical_space.h"

#include <cmath>
#include <cstdlib>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

// Rotation counter-clockwise seen from +Y. Looking down from +Y with x to the right, +z points down the screen,
// so a counter-clockwise turn takes +x toward -z.
glm::dvec2 rotate(glm::dvec2 v, double degrees) {
    const double r = degrees * M_PI / 180.0, c = std::cos(r), s = std::sin(r);
    return {c * v.x + s * v.y, -s * v.x + c * v.y};
}

}  // namespace

glm::dvec2 PhysicalSpace::toLocal(glm::dvec2 p) const { return rotate(p - centre, -rotationDegrees); }

glm::dvec2 PhysicalSpace::fromLocal(glm::dvec2 local) const { return rotate(local, rotationDegrees) + centre; }

bool PhysicalSpace::contains(glm::dvec2 p, double margin) const {
    const glm::dvec2 l = toLocal(p);
    return std::abs(l.x) <= width / 2 - margin && std::abs(l.y) <= depth / 2 - margin;
}

glm::dvec2 PhysicalSpace::closestPoint(glm::dvec2 p) const {
    const glm::dvec2 l = toLocal(p);
    const glm::dvec2 half(width / 2, depth / 2);
    return fromLocal(glm::clamp(l, -half, half));
}

double PhysicalSpace::distanceOutside(glm::dvec2 p) const { return glm::length(p - closestPoint(p)); }

std::array<glm::dvec2, 4> PhysicalSpace::corners() const {
    const double hx = width / 2, hz = depth / 2;
    // Counter-clockwise seen from +Y: (-x,+z) -> (+x,+z) -> (+x,-z) -> (-x,-z).
    return {fromLocal({-hx, hz}), fromLocal({hx, hz}), fromLocal({hx, -hz}), fromLocal({-hx, -hz})};
}

PhysicalSpace parseSpaceSize(const std::string& text) {
    const auto x = text.find_first_of("xX");
    if (x == std::string::npos) throw InputError("", "physical space '" + text + "' is not of the form WIDTHxDEPTH (metres), e.g. 4x4");
    char* end = nullptr;
    const std::string ws = text.substr(0, x), ds = text.substr(x + 1);
    const double w = std::strtod(ws.c_str(), &end);
    const bool wOk = end && *end == '\0' && !ws.empty();
    const double d = std::strtod(ds.c_str(), &end);
    const bool dOk = end && *end == '\0' && !ds.empty();
    if (!wOk || !dOk || !std::isfinite(w) || !std::isfinite(d) || w <= 0 || d <= 0)
        throw InputError("", "physical space '" + text + "' needs a positive width and depth in metres, e.g. 4x4");
    PhysicalSpace space;
    space.width = w;
    space.depth = d;
    return space;
}

}  // namespace foldvr
