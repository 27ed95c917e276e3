// The feature buffer's density and local maxima, whole (completeFeatureBuffer) or per frame around the user
// (featureBufferAround); redirect_vertex.h.
#include <algorithm>
#include <cmath>

#include "foldvr/runtime/errors.h"
#include "foldvr/runtime/redirect_vertex.h"
#include "feature_local_max.h"

namespace foldvr {

void featureBufferAround(const FeatureBuffer& global, glm::dvec2 centre, double radius, const RenderParameters& parameters,
                         FeatureBuffer& out) {
    out.texelSize = global.texelSize;
    out.origin = global.origin;
    out.localMaxMapped.clear();
    out.jacobian.clear();
    out.topView.clear();
    const size_t globalTexels = size_t(std::max(0, global.width)) * size_t(std::max(0, global.height));
    if (globalTexels == 0 || global.topView.size() != globalTexels || !(radius >= 0.0)) {
        out.width = out.height = 0;
        out.density.clear();
        out.localMax.clear();
        out.offset = global.offset;
        return;
    }
    FOLDVR_CHECK(parameters.rMax > parameters.rMin, "feature buffer: needs rMax > rMin");
    // The window's texels [x0, x1] x [y0, y1] (inclusive), and the input around them: half a local-maximum window
    // more on every side, clipped to the global buffer exactly as the global search is.
    const auto texel = [&](double v, double origin, int count) {
        return int(std::clamp(std::floor((v - origin) / global.texelSize), 0.0, double(count - 1)));
    };
    const int x0 = texel(centre.x - radius, global.origin.x, global.width), x1 = texel(centre.x + radius, global.origin.x, global.width);
    const int y0 = texel(centre.y - radius, global.origin.y, global.height), y1 = texel(centre.y + radius, global.origin.y, global.height);
    const int half = redirect_detail::localMaxHalfWindow(parameters.localMaxWindow, global.texelSize);
    const int ix0 = std::max(0, x0 - half), ix1 = std::min(global.width - 1, x1 + half);
    const int iy0 = std::max(0, y0 - half), iy1 = std::min(global.height - 1, y1 + half);
    const int iw = ix1 - ix0 + 1, ih = iy1 - iy0 + 1;
    // The input's rows keep the global order (y, then x), so the search's ties go to the same texel as globally.
    std::vector<float> input;
    std::vector<int> arg;
    input.resize(size_t(iw) * size_t(ih));
    for (int y = 0; y < ih; ++y)
        std::copy_n(&global.topView[size_t(iy0 + y) * size_t(global.width) + size_t(ix0)], iw, &input[size_t(y) * size_t(iw)]);
    redirect_detail::localMaxima(input, iw, ih, half, arg);

    out.width = x1 - x0 + 1;
    out.height = y1 - y0 + 1;
    out.offset = global.offset + glm::ivec2(x0, y0);
    const size_t n = size_t(out.width) * size_t(out.height);
    out.density.resize(n);
    out.localMax.resize(n);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            const size_t o = size_t(y) * size_t(out.width) + size_t(x);
            const size_t i = size_t(y + y0 - iy0) * size_t(iw) + size_t(x + x0 - ix0);
            out.density[o] = redirect_detail::normalisedDensity(input[i], parameters.rMin, parameters.rMax);
            const int a = arg[i];
            const int gx = ix0 + a % iw, gy = iy0 + a / iw;  // the maximum's global texel: its centre is p_max
            out.localMax[o] = glm::vec2(global.origin + global.texelSize * glm::dvec2(global.offset.x + gx + 0.5, global.offset.y + gy + 0.5));
        }
}

void completeFeatureBuffer(FeatureBuffer& tb, const RenderParameters& parameters) {
    FOLDVR_CHECK(parameters.rMax > parameters.rMin, "feature buffer: needs rMax > rMin");
    const size_t n = size_t(std::max(0, tb.width)) * size_t(std::max(0, tb.height));
    FOLDVR_CHECK(tb.topView.size() == n, "feature buffer: one top-view value per texel");
    tb.localMaxMapped.clear();
    tb.jacobian.clear();
    tb.density.resize(n);
    for (size_t i = 0; i < n; ++i) tb.density[i] = redirect_detail::normalisedDensity(tb.topView[i], parameters.rMin, parameters.rMax);
    // Local maximum in a square window of localMaxWindow metres (2 half + 1 texels) centred on each texel; its
    // texel's centre is p_max.
    const int half = redirect_detail::localMaxHalfWindow(parameters.localMaxWindow, tb.texelSize);
    std::vector<int> arg;
    redirect_detail::localMaxima(tb.topView, tb.width, tb.height, half, arg);
    tb.localMax.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const int x = arg[i] % tb.width + tb.offset.x, y = arg[i] / tb.width + tb.offset.y;
        tb.localMax[i] = glm::vec2(tb.origin + tb.texelSize * glm::dvec2(x + 0.5, y + 0.5));
    }
}

}  // namespace foldvr
