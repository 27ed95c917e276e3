#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "foldvr/core/features/feature_layers.h"

using namespace foldvr;

namespace {

ImageRGBA8 solidImage(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    ImageRGBA8 image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = image.at(x, y);
            p[0] = r, p[1] = g, p[2] = b, p[3] = 255;
        }
    return image;
}

void fillRect(ImageRGBA8& image, int x0, int y0, int x1, int y1, std::uint8_t grey) {
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            std::uint8_t* p = image.at(x, y);
            p[0] = p[1] = p[2] = grey;
        }
}

int countAbove(const ImageFloat& image, float threshold) {
    return int(std::count_if(image.pixels.begin(), image.pixels.end(), [&](float v) { return v > threshold; }));
}

glm::ivec2 argmax(const ImageFloat& image) {
    const auto it = std::max_element(image.pixels.begin(), image.pixels.end());
    const int i = int(it - image.pixels.begin());
    return {i % image.width, i / image.width};
}

// Pixel coordinates (0, 0 = centre of the top-left pixel) of a view-space point.
glm::dvec2 projectToPixel(const glm::dmat4& projection, glm::dvec3 viewPoint, int w, int h) {
    const glm::dvec4 clip = projection * glm::dvec4(viewPoint, 1.0);
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    return {(ndc.x + 1.0) / 2.0 * w - 0.5, (1.0 - ndc.y) / 2.0 * h - 0.5};
}

// A view rendered by ray casting into a convex region bounded by planes through `origin`-based normals (inward).
struct Plane {
    glm::dvec3 point, inwardNormal;
    std::uint8_t r, g, b;
};

struct SyntheticView {
    ImageRGBA8 colour;
    ImageFloat depth;
    glm::dmat4 view{1.0}, projection{1.0};
};

// The camera is inside the convex region where every plane's inward side overlaps; each pixel sees the plane its
// ray leaves the region through (the smallest positive exit distance). No plane left: background, depth 0.
// tileMetres > 0 darkens alternate cells of a 3D checkerboard of that size (texture for timings).
SyntheticView renderConvexRoom(const std::vector<Plane>& planes, glm::dvec3 eye, glm::dvec3 target, int size,
                               double fovDegrees, double tileMetres = 0.0) {
    SyntheticView v;
    v.colour = ImageRGBA8(size, size);
    v.depth = ImageFloat(size, size, 0.0f);
    v.view = glm::lookAt(eye, target, glm::dvec3(0, 1, 0));
    v.projection = glm::perspective(glm::radians(fovDegrees), 1.0, 0.05, 100.0);
    const glm::dmat4 inverseViewProjection = glm::inverse(v.projection * v.view);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double nx = (x + 0.5) / size * 2 - 1, ny = 1 - (y + 0.5) / size * 2;
            const glm::dvec4 nearH = inverseViewProjection * glm::dvec4(nx, ny, -1, 1);
            const glm::dvec4 farH = inverseViewProjection * glm::dvec4(nx, ny, 1, 1);
            const glm::dvec3 dir = glm::normalize(glm::dvec3(farH) / farH.w - glm::dvec3(nearH) / nearH.w);
            double best = INFINITY;
            const Plane* hit = nullptr;
            for (const Plane& p : planes) {
                const double dn = glm::dot(dir, p.inwardNormal);
                if (dn >= 0) continue;  // moving into this half-space: never leaves through it
                const double t = glm::dot(p.point - eye, p.inwardNormal) / dn;
                if (t > 0 && t < best) best = t, hit = &p;
            }
            std::uint8_t* px = v.colour.at(x, y);
            px[3] = 255;
            if (!hit) continue;
            px[0] = hit->r, px[1] = hit->g, px[2] = hit->b;
            const glm::dvec3 world = eye + best * dir;
            if (tileMetres > 0) {
                const glm::dvec3 cell = glm::floor(world / tileMetres + 1e-6);
                if (int(cell.x + cell.y + cell.z) % 2) px[0] = px[0] * 3 / 5, px[1] = px[1] * 3 / 5, px[2] = px[2] * 3 / 5;
            }
            const glm::dvec3 viewPoint = glm::dvec3(v.view * glm::dvec4(world, 1.0));
            v.depth.at(x, y) = float(-viewPoint.z);
        }
    return v;
}

// Two walls meeting at the vertical crease through the origin at `wallAngleDegrees` (interior angle), standing on a
// floor, seen from 3 m along the bisector at eye height. Wall colours differ only when asked; the floor always
// differs from both, so the wall-floor creases are colour edges.
struct Wedge {
    SyntheticView view;
    glm::dvec2 cornerPixel;     // the projection of the origin, where both walls and the floor meet
    glm::dvec2 wallDirections[2];  // image directions of the wall-floor creases from the corner
};

Wedge renderWedge(double wallAngleDegrees, bool distinctWallColours, int size = 256, double tileMetres = 0.0) {
    const double angle = glm::radians(wallAngleDegrees);
    const glm::dvec3 a(0, 0, 1), b(std::sin(angle), 0, std::cos(angle));  // wall directions along the floor
    const glm::dvec3 normalA = glm::normalize(b - glm::dot(a, b) * a), normalB = glm::normalize(a - glm::dot(a, b) * b);
    const std::uint8_t bR = distinctWallColours ? 40 : 230, bG = distinctWallColours ? 60 : 200,
                       bB = distinctWallColours ? 160 : 80;
    const std::vector<Plane> planes{{{0, 0, 0}, normalA, 230, 200, 80},
                                    {{0, 0, 0}, normalB, bR, bG, bB},
                                    {{0, 0, 0}, {0, 1, 0}, 120, 120, 120}};
    const glm::dvec3 bisector = glm::normalize(a + b);
    const glm::dvec3 eye = bisector * 3.0 + glm::dvec3(0, 1.6, 0);
    Wedge w;
    w.view = renderConvexRoom(planes, eye, glm::dvec3(0, 0.6, 0), size, 70.0, tileMetres);
    auto pixelOf = [&](glm::dvec3 world) {
        return projectToPixel(w.view.projection, glm::dvec3(w.view.view * glm::dvec4(world, 1.0)), size, size);
    };
    w.cornerPixel = pixelOf({0, 0, 0});
    w.wallDirections[0] = glm::normalize(pixelOf(a * 0.5) - w.cornerPixel);
    w.wallDirections[1] = glm::normalize(pixelOf(b * 0.5) - w.cornerPixel);
    return w;
}

double imageAngleDegrees(glm::dvec2 u, glm::dvec2 v) { return glm::degrees(std::acos(glm::dot(u, v))); }

// Corner pixels within `radius` of `centre`.
int cornersNear(const ImageFloat& corners, glm::dvec2 centre, double radius) {
    int n = 0;
    for (int y = 0; y < corners.height; ++y)
        for (int x = 0; x < corners.width; ++x)
            if (corners.at(x, y) > 0.5f && glm::length(glm::dvec2(x, y) - centre) <= radius) ++n;
    return n;
}

}  // namespace

TEST(FeatureLayers, SalienceOfABrightPatchPeaksOnThePatch) {
    for (int size : {256, 128, 64}) {
        ImageRGBA8 image = solidImage(size, size, 20, 20, 20);
        const int x0 = size * 5 / 8, y0 = size / 4, side = size / 8;
        fillRect(image, x0, y0, x0 + side, y0 + side, 240);
        const ImageFloat s = ittiKochSalience(image);
        ASSERT_EQ(s.width, size);
        ASSERT_EQ(s.height, size);
        const glm::ivec2 peak = argmax(s);
        EXPECT_GE(peak.x, x0) << size;
        EXPECT_LT(peak.x, x0 + side) << size;
        EXPECT_GE(peak.y, y0) << size;
        EXPECT_LT(peak.y, y0 + side) << size;
        EXPECT_FLOAT_EQ(*std::max_element(s.pixels.begin(), s.pixels.end()), 1.0f);
        // Far from the patch (opposite corner) nothing stands out.
        EXPECT_LT(s.at(size / 16, size - 1 - size / 16), 0.1f) << size;
    }
}

TEST(FeatureLayers, SalienceFindsTheOddColourOut) {
    // Equal intensity everywhere: only the colour channel can find the red patch among green.
    const int x0 = 40, y0 = 140, side = 32;
    ImageRGBA8 image = solidImage(256, 256, 40, 160, 40);
    for (int y = y0; y < y0 + side; ++y)
        for (int x = x0; x < x0 + side; ++x) {
            std::uint8_t* p = image.at(x, y);
            p[0] = 160, p[1] = 40, p[2] = 40;
        }
    const ImageFloat s = ittiKochSalience(image);
    const glm::ivec2 peak = argmax(s);
    EXPECT_GE(peak.x, x0);
    EXPECT_LT(peak.x, x0 + side);
    EXPECT_GE(peak.y, y0);
    EXPECT_LT(peak.y, y0 + side);
    EXPECT_LT(s.at(200, 40), 0.1f);
}

TEST(FeatureLayers, SalienceOfSmallImagesIsDefined) {
    // 32 px has a single centre-surround pair (2, 5); below that there is none and salience is zero.
    for (int size : {32, 16, 1}) {
        ImageRGBA8 image = solidImage(size, size, 20, 20, 20);
        fillRect(image, 0, 0, std::max(1, size / 4), std::max(1, size / 4), 240);
        const ImageFloat s = ittiKochSalience(image);
        ASSERT_EQ(int(s.pixels.size()), size * size);
        for (float v : s.pixels) {
            EXPECT_TRUE(std::isfinite(v));
            EXPECT_GE(v, 0.0f);
            EXPECT_LE(v, 1.0f);
        }
    }
}

TEST(FeatureLayers, UniformViewHasNoFeatures) {
    const ImageRGBA8 colour = solidImage(128, 96, 90, 140, 200);
    const ImageFloat depth(128, 96, 2.5f);
    const glm::dmat4 projection = glm::perspective(glm::radians(90.0), 128.0 / 96.0, 0.05, 100.0);
    const ViewLayers layers = computeViewLayers(colour, depth, projection, BakeParameters{});
    EXPECT_EQ(countAbove(layers.salience, 0.0f), 0);
    EXPECT_EQ(countAbove(layers.edges, 0.0f), 0);
    EXPECT_EQ(countAbove(layers.lines, 0.0f), 0);
    EXPECT_EQ(countAbove(layers.corners, 0.0f), 0);
    EXPECT_TRUE(layers.segments.empty());
}

TEST(FeatureLayers, CheckerboardHasManyEdgesAndLines) {
    const int size = 256, square = 32;
    ImageRGBA8 colour = solidImage(size, size, 30, 30, 30);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            if ((x / square + y / square) % 2) fillRect(colour, x, y, x + 1, y + 1, 220);
    const ImageFloat depth(size, size, 3.0f);
    const BakeParameters parameters;
    const ImageFloat edges = detectEdges(colour, depth, parameters);
    // 7 interior boundaries each way, 256 px long: about 2 * 7 * 256 edge pixels.
    EXPECT_GT(countAbove(edges, 0.5f), 2 * 7 * size * 8 / 10);
    EXPECT_LT(countAbove(edges, 0.5f), 2 * 7 * size * 2);
    const std::vector<ImageSegment> segments = detectLineSegments(edges, parameters);
    EXPECT_GE(segments.size(), 14u);
    const ImageFloat lines = drawSegments(segments, size, size);
    EXPECT_GT(countAbove(lines, 0.5f), 2 * 7 * size / 2);
    for (float v : lines.pixels) EXPECT_TRUE(v == 0.0f || v == 1.0f);
}

TEST(FeatureLayers, DepthEdgesFollowTheSilhouetteOnly) {
    // A square in front of empty background, same colour as the background: only depth can see it.
    const int size = 128, x0 = 40, x1 = 90, y0 = 30, y1 = 100;
    const ImageRGBA8 colour = solidImage(size, size, 100, 100, 100);
    ImageFloat depth(size, size, 0.0f);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) depth.at(x, y) = 4.0f;
    const BakeParameters parameters;
    const ImageFloat edges = detectEdges(colour, depth, parameters);
    int onSilhouette = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            if (edges.at(x, y) < 0.5f) continue;
            // Distance to the square's boundary (between pixels x0-1 and x0, etc.): at most one pixel.
            const bool nearVertical = (x >= x0 - 1 && x <= x0) || (x >= x1 - 1 && x <= x1);
            const bool nearHorizontal = (y >= y0 - 1 && y <= y0) || (y >= y1 - 1 && y <= y1);
            const bool inSpanX = x >= x0 - 1 && x <= x1, inSpanY = y >= y0 - 1 && y <= y1;
            EXPECT_TRUE((nearVertical && inSpanY) || (nearHorizontal && inSpanX)) << x << "," << y;
            ++onSilhouette;
        }
    EXPECT_GT(onSilhouette, 2 * ((x1 - x0) + (y1 - y0)) * 8 / 10);
    // Scale-independent: the same scene ten times larger gives the same edges.
    ImageFloat scaled = depth;
    for (float& d : scaled.pixels) d *= 10.0f;
    EXPECT_EQ(detectEdges(colour, scaled, parameters).pixels, edges.pixels);
}

TEST(FeatureLayers, SlantedPlaneHasNoDepthEdges) {
    // One uniformly coloured wall filling the view at 60 degrees to the view direction: depth varies smoothly.
    const Plane wall{{0, 0, -3}, glm::normalize(glm::dvec3(std::sin(glm::radians(60.0)), 0, std::cos(glm::radians(60.0)))),
                     150, 150, 150};
    const SyntheticView v = renderConvexRoom({wall}, {0, 0, 0}, {0, 0, -1}, 256, 60.0);
    ASSERT_GT(countAbove(v.depth, 0.0f), 256 * 256 - 1);
    EXPECT_EQ(countAbove(detectEdges(v.colour, v.depth, BakeParameters{}), 0.5f), 0);
}

TEST(FeatureLayers, UnprojectPixelInvertsTheProjection) {
    const int w = 200, h = 100;
    const glm::dmat4 perspective = glm::perspective(glm::radians(75.0), double(w) / h, 0.1, 50.0);
    const glm::dmat4 orthographic = glm::ortho(-4.0, 4.0, -2.0, 2.0, 0.0, 20.0);
    for (const glm::dmat4& projection : {perspective, orthographic})
        for (const glm::dvec3 p : {glm::dvec3(0.3, -0.2, -2.0), glm::dvec3(-1.5, 0.7, -7.5)}) {
            const glm::dvec2 pixel = projectToPixel(projection, p, w, h);
            const glm::dvec3 q = unprojectPixel(pixel, -p.z, glm::inverse(projection), w, h);
            EXPECT_NEAR(glm::length(q - p), 0.0, 1e-9);
        }
}

TEST(FeatureLayers, RightAngleCornerIsFoundIn3DNotInTheImage) {
    // Same-coloured walls: the only lines are the two wall-floor creases, meeting at the room's corner.
    const Wedge w = renderWedge(90.0, false);
    // Seen from above, the 3D right angle is far from 90 degrees in the image: a 2D test would miss it.
    EXPECT_GT(std::abs(imageAngleDegrees(w.wallDirections[0], w.wallDirections[1]) - 90.0), 25.0);
    const BakeParameters parameters;
    const ViewLayers layers = computeViewLayers(w.view.colour, w.view.depth, w.view.projection, parameters);
    EXPECT_GE(layers.segments.size(), 2u);
    EXPECT_GT(cornersNear(layers.corners, w.cornerPixel, 6.0), 0);
    EXPECT_EQ(cornersNear(layers.corners, w.cornerPixel, 1e9), cornersNear(layers.corners, w.cornerPixel, 10.0));
}

TEST(FeatureLayers, WallsAt135DegreesMakeNoCorner) {
    const Wedge w = renderWedge(135.0, false);
    const ViewLayers layers = computeViewLayers(w.view.colour, w.view.depth, w.view.projection, BakeParameters{});
    EXPECT_GE(layers.segments.size(), 2u);
    // The creases are detected and meet at the corner, yet their 3D angle is 135 degrees.
    EXPECT_GT(cornersNear(layers.lines, w.cornerPixel, 6.0), 0);
    EXPECT_EQ(countAbove(layers.corners, 0.5f), 0);
}

TEST(FeatureLayers, VerticalCreaseMeetsTheFloorAtARightAngleWhateverTheWallAngle) {
    // Distinct wall colours add the vertical crease, which is perpendicular to both floor creases in 3D.
    for (double wallAngle : {90.0, 135.0}) {
        const Wedge w = renderWedge(wallAngle, true);
        const ViewLayers layers = computeViewLayers(w.view.colour, w.view.depth, w.view.projection, BakeParameters{});
        EXPECT_GE(layers.segments.size(), 3u) << wallAngle;
        EXPECT_GT(cornersNear(layers.corners, w.cornerPixel, 6.0), 0) << wallAngle;
    }
}

TEST(FeatureLayers, CornerToleranceDecides) {
    // Walls at 120 degrees are 30 degrees off a right angle: rejected at the default 15, accepted at 40.
    const Wedge w = renderWedge(120.0, false);
    BakeParameters parameters;
    EXPECT_EQ(countAbove(computeViewLayers(w.view.colour, w.view.depth, w.view.projection, parameters).corners, 0.5f), 0);
    parameters.cornerToleranceDegrees = 40.0;
    const ViewLayers layers = computeViewLayers(w.view.colour, w.view.depth, w.view.projection, parameters);
    EXPECT_GT(cornersNear(layers.corners, w.cornerPixel, 6.0), 0);
}

// Timings for the comments in core/src/feature_*.cpp; run with --gtest_also_run_disabled_tests.
TEST(FeatureLayers, DISABLED_Timing) {
    const Wedge plain = renderWedge(90.0, true);
    const Wedge tiled = renderWedge(90.0, true, 256, 0.25);
    SyntheticView noisy = plain.view;
    std::mt19937 random(7);
    for (auto& v : noisy.colour.pixels) v = std::uint8_t(random() & 0xff);
    const BakeParameters parameters;
    const int repeats = 20;
    // The fastest of several runs: the build machine is shared, the minimum is the least disturbed.
    auto time = [&](const char* name, auto&& f) {
        double best = INFINITY;
        for (int i = 0; i < repeats; ++i) {
            const auto start = std::chrono::steady_clock::now();
            f();
            best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
        std::printf("  %-10s %.3f ms\n", name, best);
    };
    const std::pair<const char*, const SyntheticView*> views[] = {
        {"plain room corner", &plain.view}, {"tiled room corner (0.25 m tiles)", &tiled.view}, {"uniform noise", &noisy}};
    for (const auto& entry : views) {
        const char* name = entry.first;
        const SyntheticView* v = entry.second;  // a plain variable: clang 14 cannot capture structured bindings
        ImageFloat edges, unused;
        std::vector<ImageSegment> segments;
        time("salience", [&] { unused = ittiKochSalience(v->colour); });
        time("edges", [&] { edges = detectEdges(v->colour, v->depth, parameters); });
        time("hough", [&] { segments = detectLineSegments(edges, parameters); });
        time("draw", [&] { unused = drawSegments(segments, 256, 256); });
        time("corners", [&] { unused = detectRightAngleCorners(segments, v->depth, v->projection, parameters); });
        std::printf("%s, 256x256: %zu segments, %d corner pixels\n", name, segments.size(), countAbove(unused, 0.5f));
    }
}
