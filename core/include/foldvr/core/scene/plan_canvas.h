#pragma once
// A top-view drawing surface in world units: the floor plan (+x to the right, +z down, as the top view renders),
// for figures of M, M', the masses and P (fold animation frames, reports). Drawing is OpenCV's (anti-aliased).
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/core/scene/image.h"

namespace foldvr {

struct Rgba {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

class PlanCanvas {
public:
    // World rectangle [lo, hi] (x, z) mapped into `widthPx` pixels (height follows the aspect), with a margin.
    PlanCanvas(glm::dvec2 lo, glm::dvec2 hi, int widthPx, Rgba background = {24, 24, 28, 255}, int marginPx = 12);
    // Draws over `background`, whose pixels cover exactly the world rectangle [lo, hi] (a top-view render).
    PlanCanvas(const ImageRGBA8& background, glm::dvec2 lo, glm::dvec2 hi);
    ~PlanCanvas();
    PlanCanvas(PlanCanvas&&) noexcept;

    glm::dvec2 toPixel(glm::dvec2 world) const;
    void line(glm::dvec2 a, glm::dvec2 b, Rgba colour, int thicknessPx = 1);
    void polygon(const std::vector<glm::dvec2>& points, Rgba colour, int thicknessPx = 1, bool filled = false);
    void disc(glm::dvec2 centre, int radiusPx, Rgba colour);
    void text(glm::dvec2 pixel, const std::string& text, Rgba colour, double scale = 0.5);  // at a pixel position
    ImageRGBA8 image() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Colours of the sensitivity levels 0..3 (blue, green, orange, red), used wherever masses are drawn.
Rgba levelColour(int level);

}  // namespace foldvr
