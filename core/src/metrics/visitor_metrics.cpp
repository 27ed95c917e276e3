// The visitor metrics of one frame and of a walk (visitor_metrics.h). SSIM is OpenCV contrib's quality module.
#include "foldvr/core/metrics/visitor_metrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <unordered_map>

#include <opencv2/core.hpp>
#include <opencv2/quality.hpp>

#include "foldvr/core/metrics/distortion_metrics.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

// Linear depths of the same surface in two renders (the drawn faces are the scene's triangles cut into pieces in
// their own planes) agree to float rounding; a few millimetres plus 0.2 % absorbs that and nothing else.
bool sameSurface(float a, float b) { return std::abs(a - b) <= 0.005f + 0.002f * std::max(a, b); }

enum Mark : std::uint8_t { kNone = 0, kHole = 1, kGhost = 2, kCutOff = 3, kFaded = 4, kDisplaced = 5 };

// Per scene face, the box of the drawn frame's pixels that show it (empty: not shown).
struct FaceBox {
    int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max(), x1 = -1, y1 = -1;
    void add(int x, int y) { x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y); }
    bool near(int x, int y, int margin) const { return x >= x0 - margin && x <= x1 + margin && y >= y0 - margin && y <= y1 + margin; }
    bool empty() const { return x1 < 0; }
    void add(const FaceBox& b) {
        if (b.empty()) return;
        add(b.x0, b.y0), add(b.x1, b.y1);
    }
};

// A scene triangle's corner by its position: a mesh's seams repeat a vertex at one position, and the triangles on
// either side of a seam still touch there.
using Corner = std::array<float, 3>;
struct CornerHash {
    size_t operator()(const Corner& c) const {
        std::uint32_t bits[3];
        std::memcpy(bits, c.data(), sizeof bits);
        return size_t(bits[0]) * 73856093u ^ size_t(bits[1]) * 19349663u ^ size_t(bits[2]) * 83492791u;
    }
};
Corner cornerOf(const Scene& scene, std::uint32_t triangle, int k) {
    const glm::vec3 p = scene.vertices[scene.indices[3 * size_t(triangle) + size_t(k)]].position;
    return {p.x, p.y, p.z};
}

// A pixel the visitor sees as fog: nothing drawn (the clear colour is the fog's), or a face faded all the way to
// the fog colour, to within 3 of 255 levels per channel (under 1.2 % of the range, below what a viewer tells
// apart on a flat grey). Where both frames show fog, the visitor sees no difference: neither a hole nor a ghost.
bool looksLikeFog(const ImageRGBA8& colour, size_t i, std::uint8_t fog) {
    const std::uint8_t* p = &colour.pixels[4 * i];
    if (p[3] == 0) return true;
    for (int c = 0; c < 3; ++c)
        if (std::abs(int(p[c]) - int(fog)) > 3) return false;
    return true;
}

// The frames' sizes: `conventional` and `drawn` extend the redirected frame by `guard` pixels on every side.
struct Frame {
    int width = 0, height = 0, guard = 0;
    int guardedWidth() const { return width + 2 * guard; }
    size_t pixels() const { return size_t(width) * size_t(height); }
    // The guarded frames' index of the redirected frame's pixel (x, y), which may lie in the band.
    size_t guarded(int x, int y) const { return size_t(y + guard) * size_t(guardedWidth()) + size_t(x + guard); }
};

Frame checkSizes(const RenderedView& conventional, const RenderedView& drawn, const RenderedView& redirected, int guard) {
    FOLDVR_CHECK(guard >= 0, "a guard band of negative width");
    const Frame frame{conventional.depth.width - 2 * guard, conventional.depth.height - 2 * guard, guard};
    FOLDVR_CHECK(frame.width > 0 && frame.height > 0, "visitor metrics need frames wider than their guard band");
    const size_t guarded = size_t(conventional.depth.width) * size_t(conventional.depth.height);
    FOLDVR_CHECK(conventional.depth.pixels.size() == guarded && drawn.depth.pixels.size() == guarded && drawn.faceIds.size() == guarded &&
                     redirected.faceIds.size() == frame.pixels(),
                 "visitor metrics need three frames of one size (the conventional and drawn ones with their guard band), two of them "
                 "with face ids");
    return frame;
}

// Whether the redirected frame at pixel i shows the surface the drawn frame shows there or at a pixel beside it (the
// same depth): a face seen nowhere in the conventional frame, but on the surface it shows, is no other fold. The
// triangles of a dense mesh (a statue, a railing) are smaller than a pixel, and which of them covers a pixel
// changes with a turn of a hundredth of a degree; nor is a wall's next triangle, turned into view at the frame's
// edge, anything but the wall (docs/method.md "What the visitor sees").
bool showsTheDrawnSurface(const RenderedView& drawn, const std::vector<char>& shownAndDrawn, const RenderedView& redirected,
                          const Frame& frame, int x, int y) {
    if (redirected.depth.pixels.size() != frame.pixels()) return false;
    const float depth = redirected.depth.pixels[size_t(y) * size_t(frame.width) + size_t(x)];
    if (!(depth > 0.0f)) return false;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int u = x + dx, v = y + dy;
            if (u < -frame.guard || v < -frame.guard || u >= frame.width + frame.guard || v >= frame.height + frame.guard) continue;
            const size_t j = frame.guarded(u, v);
            if (shownAndDrawn[j] && sameSurface(drawn.depth.pixels[j], depth)) return true;
        }
    return false;
}

// Per pixel: whether the conventional frame's face there is one of those drawn (the drawn render shows the same
// surface), and the set of faces so visible, in the guard band too.
std::vector<std::uint8_t> marks(const RenderedView& conventional, const RenderedView& drawn, const RenderedView& redirected,
                                const std::vector<std::uint32_t>& sourceTriangle, double fogGrey, const Scene* scene, int guard) {
    const Frame frame = checkSizes(conventional, drawn, redirected, guard);
    const auto fog = std::uint8_t(std::lround(std::clamp(fogGrey, 0.0, 1.0) * 255.0));
    const bool colours = drawn.colour.pixels.size() == 4 * drawn.faceIds.size() &&
                         redirected.colour.pixels.size() == 4 * redirected.faceIds.size();
    const size_t n = frame.pixels();
    const auto source = [&](std::uint32_t id) {
        FOLDVR_CHECK(id >= 1 && id - 1 < sourceTriangle.size(), "face id outside the redirected scene");
        return sourceTriangle[id - 1];
    };
    std::vector<std::uint8_t> out(n, kNone);
    std::vector<char> shownAndDrawn(drawn.faceIds.size(), 0);  // per guarded pixel
    std::unordered_map<std::uint32_t, FaceBox> visible;  // the faces the conventional frame shows, where (in the redirected frame's pixels)
    for (int y = -guard; y < frame.height + guard; ++y)
        for (int x = -guard; x < frame.width + guard; ++x) {
            const size_t j = frame.guarded(x, y);
            const float c = conventional.depth.pixels[j];
            if (!(c > 0.0f)) continue;
            const bool inFrame = x >= 0 && y >= 0 && x < frame.width && y < frame.height;
            if (drawn.faceIds[j] != 0 && sameSurface(c, drawn.depth.pixels[j])) {
                shownAndDrawn[j] = 1;
                visible[source(drawn.faceIds[j])].add(x, y);
            } else if (inFrame) {
                out[size_t(y) * size_t(frame.width) + size_t(x)] = kCutOff;
            }
        }
    // With the scene: the corners of the faces shown, each with the box of the shown faces that touch it, and per
    // face seen nowhere, the box of the shown faces it touches (empty: it touches none).
    std::unordered_map<Corner, FaceBox, CornerHash> shownCorners;
    std::unordered_map<std::uint32_t, FaceBox> touching;
    if (scene) {
        for (const auto& [triangle, box] : visible)
            if (3 * size_t(triangle) + 2 < scene->indices.size())
                for (int k = 0; k < 3; ++k) shownCorners[cornerOf(*scene, triangle, k)].add(box);
    }
    const auto boxOfShownNeighbours = [&](std::uint32_t triangle) -> const FaceBox& {
        const auto [it, added] = touching.try_emplace(triangle);
        if (added && 3 * size_t(triangle) + 2 < scene->indices.size())
            for (int k = 0; k < 3; ++k)
                if (const auto c = shownCorners.find(cornerOf(*scene, triangle, k)); c != shownCorners.end()) it->second.add(c->second);
        return it->second;
    };
    const int margin = visitorGuardPixels(frame.height);  // the displaced margin, which the guard band equals
    for (size_t i = 0; i < n; ++i) {
        const int x = int(i % size_t(frame.width)), y = int(i / size_t(frame.width));
        const size_t j = frame.guarded(x, y);
        const std::uint32_t r = redirected.faceIds[i];
        const bool redirectedFog = r == 0 || (colours && looksLikeFog(redirected.colour, i, fog));
        const bool drawnFog = colours && looksLikeFog(drawn.colour, j, fog);
        if (redirectedFog) {
            // Nothing, or all fog, where the drawn frame shows a face that has not faded: a hole.
            if (shownAndDrawn[j]) out[i] = drawnFog ? kFaded : kHole;
        } else if (const auto face = visible.find(source(r)); face != visible.end()) {
            if (!face->second.near(x, y, margin)) out[i] = kDisplaced;
        } else if (const FaceBox* beside = scene ? &boxOfShownNeighbours(source(r)) : nullptr; beside && !beside->empty()) {
            // Seen nowhere, but touching faces that are: the same surface, whose triangles smaller than a pixel the
            // conventional frame's samples missed, or the next triangle of a wall turned into view; it is
            // displaced where it lies far from them.
            if (!beside->near(x, y, margin)) out[i] = kDisplaced;
        } else if (!showsTheDrawnSurface(drawn, shownAndDrawn, redirected, frame, x, y)) {
            out[i] = kGhost;
        }
    }
    return out;
}

cv::Mat greyOverFog(const ImageRGBA8& image, double fogGrey) {
    cv::Mat grey(image.height, image.width, CV_8UC1);
    const auto fog = std::uint8_t(std::lround(std::clamp(fogGrey, 0.0, 1.0) * 255.0));
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            const double a = p[3] / 255.0;
            const double luma = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
            grey.at<std::uint8_t>(y, x) = std::uint8_t(std::lround(a * luma + (1.0 - a) * fog));
        }
    return grey;
}

}  // namespace

int visitorGuardPixels(int height) { return int(std::lround(kDisplacedFraction * height)); }

RenderedView withoutGuard(const RenderedView& guarded, int guard) {
    if (guard == 0) return guarded;
    const int width = guarded.depth.width - 2 * guard, height = guarded.depth.height - 2 * guard;
    FOLDVR_CHECK(width > 0 && height > 0, "a frame narrower than its guard band");
    RenderedView out;
    out.depth = ImageFloat(width, height);
    if (!guarded.colour.pixels.empty()) out.colour = ImageRGBA8(width, height);
    if (!guarded.faceIds.empty()) out.faceIds.assign(size_t(width) * size_t(height), 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const size_t from = size_t(y + guard) * size_t(guarded.depth.width) + size_t(x + guard), to = size_t(y) * size_t(width) + size_t(x);
            out.depth.pixels[to] = guarded.depth.pixels[from];
            if (!out.colour.pixels.empty()) std::memcpy(&out.colour.pixels[4 * to], &guarded.colour.pixels[4 * from], 4);
            if (!out.faceIds.empty()) out.faceIds[to] = guarded.faceIds[from];
        }
    return out;
}

std::vector<std::uint8_t> visitorPixelMarks(const RenderedView& conventional, const RenderedView& drawn, const RenderedView& redirected,
                                            const std::vector<std::uint32_t>& sourceTriangle, double fogGrey, const Scene* scene, int guard) {
    return marks(conventional, drawn, redirected, sourceTriangle, fogGrey, scene, guard);
}

double frameSsim(const ImageRGBA8& a, const ImageRGBA8& b, double fogGrey) {
    FOLDVR_CHECK(a.width == b.width && a.height == b.height, "SSIM needs two frames of one size");
    const cv::Scalar s = cv::quality::QualitySSIM::compute(greyOverFog(a, fogGrey), greyOverFog(b, fogGrey), cv::noArray());
    return s[0];
}

VisitorFrameScore scoreVisitorFrame(const RenderedView& conventional, const RenderedView& drawn, const RenderedView& redirected,
                                    const std::vector<std::uint32_t>& sourceTriangle, double fogGrey, const Scene* scene, int guard) {
    const std::vector<std::uint8_t> m = marks(conventional, drawn, redirected, sourceTriangle, fogGrey, scene, guard);
    VisitorFrameScore score;
    const double n = double(std::max<size_t>(1, m.size()));
    for (const std::uint8_t k : m) {
        score.holes += k == kHole;
        score.ghosts += k == kGhost;
        score.cutOff += k == kCutOff;
        score.faded += k == kFaded;
        score.displaced += k == kDisplaced;
    }
    score.holes /= n;
    score.ghosts /= n;
    score.cutOff /= n;
    score.faded /= n;
    score.displaced /= n;
    score.ssim = frameSsim(redirected.colour, guard == 0 ? drawn.colour : withoutGuard(drawn, guard).colour, fogGrey);
    return score;
}

VisitorSummary summariseVisitorFrames(const std::vector<VisitorFrameScore>& frames, const std::vector<double>& headMotionSsim) {
    VisitorSummary s;
    s.frames = frames.size();
    const auto statistic = [&](double VisitorFrameScore::*field, bool higherIsBetter) {
        std::vector<double> v;
        for (const VisitorFrameScore& f : frames) v.push_back(f.*field);
        VisitorStatistic out;
        out.median = quantile(v, 0.5);
        out.p90 = quantile(v, higherIsBetter ? 0.1 : 0.9);
        out.worst = v.empty() ? 0.0 : higherIsBetter ? *std::min_element(v.begin(), v.end()) : *std::max_element(v.begin(), v.end());
        return out;
    };
    s.holes = statistic(&VisitorFrameScore::holes, false);
    s.ghosts = statistic(&VisitorFrameScore::ghosts, false);
    s.cutOff = statistic(&VisitorFrameScore::cutOff, false);
    s.faded = statistic(&VisitorFrameScore::faded, false);
    s.displaced = statistic(&VisitorFrameScore::displaced, false);
    s.ssim = statistic(&VisitorFrameScore::ssim, true);
    s.ssimHeadMotionMedian = headMotionSsim.empty() ? 1.0 : quantile(headMotionSsim, 0.5);
    return s;
}

std::vector<std::string> visitorGoalMisses(const VisitorSummary& s) {
    std::vector<std::string> misses;
    char line[160];
    const auto miss = [&](bool failed, const char* what, double value, const char* goal) {
        if (!failed) return;
        // A few stray pixels miss "median 0" too: printed to two decimals they would read as the goal itself.
        const double percent = 100.0 * value;
        const int decimals = percent > 0.0 && percent < 0.01 ? 4 : 2;
        std::snprintf(line, sizeof line, "%s %.*f %% (goal: %s)", what, decimals, percent, goal);
        misses.emplace_back(line);
    };
    miss(s.holes.median > 0.0, "holes, median frame:", s.holes.median, "0 %");
    miss(s.holes.p90 >= 0.01, "holes, 90th percentile:", s.holes.p90, "under 1 %");
    miss(s.holes.worst >= 0.05, "holes, worst frame:", s.holes.worst, "under 5 %");
    miss(s.ghosts.worst >= 0.01, "ghosts, worst frame:", s.ghosts.worst, "under 1 % in every frame");
    return misses;
}

}  // namespace foldvr
