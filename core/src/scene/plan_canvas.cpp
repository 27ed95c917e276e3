#include "foldvr/core/scene/plan_canvas.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

#include <glm/common.hpp>

namespace foldvr {

struct PlanCanvas::Impl {
    cv::Mat bgra;
    glm::dvec2 lo;
    double scale = 1.0;  // pixels per metre
    int margin = 0;
};

namespace {
cv::Scalar toScalar(Rgba c) { return cv::Scalar(c.b, c.g, c.r, c.a); }
}  // namespace

PlanCanvas::PlanCanvas(glm::dvec2 lo, glm::dvec2 hi, int widthPx, Rgba background, int marginPx) : impl_(std::make_unique<Impl>()) {
    const glm::dvec2 size = glm::max(hi - lo, glm::dvec2(1e-6));
    impl_->lo = lo;
    impl_->margin = marginPx;
    impl_->scale = double(std::max(16, widthPx - 2 * marginPx)) / size.x;
    const int heightPx = int(size.y * impl_->scale) + 2 * marginPx;
    impl_->bgra = cv::Mat(std::clamp(heightPx, 16, 16384), std::max(16, widthPx), CV_8UC4, toScalar(background));
}

PlanCanvas::PlanCanvas(const ImageRGBA8& background, glm::dvec2 lo, glm::dvec2 hi) : impl_(std::make_unique<Impl>()) {
    cv::Mat rgba(background.height, background.width, CV_8UC4, const_cast<std::uint8_t*>(background.pixels.data()));
    cv::cvtColor(rgba, impl_->bgra, cv::COLOR_RGBA2BGRA);
    impl_->lo = lo;
    impl_->margin = 0;
    impl_->scale = double(background.width) / std::max(hi.x - lo.x, 1e-6);
}

PlanCanvas::~PlanCanvas() = default;
PlanCanvas::PlanCanvas(PlanCanvas&&) noexcept = default;

glm::dvec2 PlanCanvas::toPixel(glm::dvec2 w) const {
    return {impl_->margin + (w.x - impl_->lo.x) * impl_->scale, impl_->margin + (w.y - impl_->lo.y) * impl_->scale};
}

// OpenCV draws with sub-pixel precision given integer coordinates scaled by 2^shift.
constexpr int kShift = 4;
static cv::Point fixedPoint(glm::dvec2 p) { return cv::Point(int(p.x * (1 << kShift)), int(p.y * (1 << kShift))); }

void PlanCanvas::line(glm::dvec2 a, glm::dvec2 b, Rgba colour, int thicknessPx) {
    cv::line(impl_->bgra, fixedPoint(toPixel(a)), fixedPoint(toPixel(b)), toScalar(colour), thicknessPx, cv::LINE_AA, kShift);
}

void PlanCanvas::polygon(const std::vector<glm::dvec2>& points, Rgba colour, int thicknessPx, bool filled) {
    std::vector<cv::Point> pts;
    for (const glm::dvec2& p : points) pts.push_back(fixedPoint(toPixel(p)));
    if (filled) cv::fillPoly(impl_->bgra, std::vector<std::vector<cv::Point>>{pts}, toScalar(colour), cv::LINE_AA, kShift);
    else cv::polylines(impl_->bgra, pts, true, toScalar(colour), thicknessPx, cv::LINE_AA, kShift);
}

void PlanCanvas::disc(glm::dvec2 centre, int radiusPx, Rgba colour) {
    cv::circle(impl_->bgra, fixedPoint(toPixel(centre)), radiusPx << kShift, toScalar(colour), cv::FILLED, cv::LINE_AA, kShift);
}

void PlanCanvas::text(glm::dvec2 pixel, const std::string& text, Rgba colour, double scale) {
    cv::putText(impl_->bgra, text, cv::Point(int(pixel.x), int(pixel.y)), cv::FONT_HERSHEY_SIMPLEX, scale, toScalar(colour), 1, cv::LINE_AA);
}

ImageRGBA8 PlanCanvas::image() const {
    cv::Mat rgba;
    cv::cvtColor(impl_->bgra, rgba, cv::COLOR_BGRA2RGBA);
    ImageRGBA8 out(rgba.cols, rgba.rows);
    std::copy(rgba.datastart, rgba.dataend, out.pixels.begin());
    return out;
}

Rgba levelColour(int level) {
    static const Rgba kLevels[4] = {{70, 130, 230, 255}, {90, 200, 110, 255}, {240, 170, 50, 255}, {230, 60, 60, 255}};
    return kLevels[std::clamp(level, 0, 3)];
}

}  // namespace foldvr
