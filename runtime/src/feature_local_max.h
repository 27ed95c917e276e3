#pragma once
// The local maximum of f in a square window, per texel of a top-view image (paper Alg. 3, lines 2-3): shared by the
// whole-scene feature buffer (completeFeatureBuffer) and the per-frame one around the user (featureBufferAround),
// both in redirect_feature_window.cpp, so that both find the same p_max wherever the window lies inside the image.
#include <algorithm>
#include <cstddef>
#include <deque>
#include <vector>

namespace foldvr::redirect_detail {

// Sliding maximum with argmax over windows [i - half, i + half] (clipped) of a line of `count` values read through
// value(j); ties go to the lowest j (a monotonic deque that keeps equal earlier entries in front).
template <class Value>
void slidingArgmax(int count, int half, const Value& value, std::vector<int>& argmax) {
    argmax.assign(size_t(count), 0);
    std::deque<int> window;
    int next = 0;
    for (int i = 0; i < count; ++i) {
        for (; next <= std::min(count - 1, i + half); ++next) {
            while (!window.empty() && value(window.back()) < value(next)) window.pop_back();
            window.push_back(next);
        }
        while (window.front() < i - half) window.pop_front();
        argmax[size_t(i)] = window.front();
    }
}

// arg[i] = the index (in `top`, row-major width x height) of the largest value in the (2 half + 1)^2 window centred
// on texel i, clipped to the image. Separable: rows, then columns over the row results. Lowest y among tied rows,
// and within that row the lowest x, is the lowest index: ties go to the lowest index. (OpenCV's dilate gives the
// maximum but not where it is, and the deque is O(1) per texel whatever the window.)
inline void localMaxima(const std::vector<float>& top, int width, int height, int half, std::vector<int>& arg) {
    const size_t n = size_t(width) * size_t(height);
    std::vector<int> rowArg(n), line;
    for (int y = 0; y < height; ++y) {
        const size_t base = size_t(y) * size_t(width);
        slidingArgmax(width, half, [&](int x) { return top[base + size_t(x)]; }, line);
        for (int x = 0; x < width; ++x) rowArg[base + size_t(x)] = int(base) + line[size_t(x)];
    }
    arg.resize(n);
    for (int x = 0; x < width; ++x) {
        auto at = [&](int y) { return size_t(y) * size_t(width) + size_t(x); };
        slidingArgmax(height, half, [&](int y) { return top[size_t(rowArg[at(y)])]; }, line);
        for (int y = 0; y < height; ++y) arg[at(y)] = rowArg[at(line[size_t(y)])];
    }
}

// Texels of half the local-maximum window (the window is 2 half + 1 texels wide).
inline int localMaxHalfWindow(double windowMetres, double texelSize) { return int(0.5 * windowMetres / texelSize); }

// f clamped to [rMin, rMax] and normalised (Alg. 3 line 4); empty texels (below 0) have no density.
inline float normalisedDensity(float f, double rMin, double rMax) {
    if (f < 0.0f) return 0.0f;
    return float(std::clamp((double(f) - rMin) / (rMax - rMin), 0.0, 1.0));
}

}  // namespace foldvr::redirect_detail
