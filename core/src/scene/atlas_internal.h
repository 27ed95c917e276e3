#pragma once
// Declarations shared by the atlas sources (atlas.h describes the method): charts, per-chart rasterisation and
// rectangle packing. Not part of the public API.
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace foldvr {
struct Scene;
}

namespace foldvr::atlas_detail {

// Triangles grouped into nearly planar, edge-connected charts (atlas_charts.cpp).
struct ChartSet {
    std::vector<std::int32_t> triangleChart;  // per triangle
    std::vector<std::uint32_t> chartStart;    // chartCount + 1 offsets into chartTriangles
    std::vector<std::int32_t> chartTriangles; // triangles of chart c: [chartStart[c], chartStart[c + 1]), ascending
    std::vector<glm::dvec3> chartNormal;      // unit seed normal (projection direction); +Y for degenerate charts
    size_t chartCount() const { return chartNormal.size(); }
};

// Unit normal of triangle t, or (0, 0, 0) when it is degenerate (no reliable normal).
glm::dvec3 triangleNormal(const Scene& scene, size_t t);

ChartSet buildCharts(const Scene& scene, double coneDegrees);

// An orthonormal in-plane basis for projecting onto the plane of `normal`: for walls u is horizontal and v
// vertical, for floors and ceilings u = +X, so axis-aligned architecture gives axis-aligned rectangles.
void planeBasis(const glm::dvec3& normal, glm::dvec3& u, glm::dvec3& v);

// One chart rasterised in its own frame, cropped to its non-empty texels (atlas_raster.cpp).
struct ChartRaster {
    int width = 0, height = 0;                 // texels
    std::vector<std::int32_t> triangle;        // width * height scene triangle indices, -1 = empty
    std::vector<glm::vec2> barycentric;        // (b1, b2) per texel
    std::vector<std::int32_t> triangles;       // the triangles kept in the chart, ascending
    std::vector<glm::vec2> cornerTexel;        // 3 per kept triangle: corner position in this frame, texel units
    size_t covered = 0;                        // texels whose centre lies inside their triangle
};

// Rasterises `triangles` projected along `normal` at `texelsPerMetre`. Left out of the raster: triangles that
// cover a texel centre already inside an earlier triangle lying elsewhere in 3D (the chart overlaps itself in
// its plane), appended to `overlapping` to form another chart; and triangles that end up owning no texel centre
// inside them, appended to `orphans` (they get single-texel charts).
ChartRaster rasteriseChart(const Scene& scene, const std::vector<std::int32_t>& triangles, const glm::dvec3& normal,
                           double texelsPerMetre, std::vector<std::int32_t>& orphans,
                           std::vector<std::int32_t>& overlapping);

// Extent in metres of `triangles` projected onto the plane of `normal` (to fit huge charts into a page).
glm::dvec2 projectedExtent(const Scene& scene, const std::vector<std::int32_t>& triangles, const glm::dvec3& normal);

// Where a rectangle went: page and lower-left texel.
struct PackedRect {
    int page = 0, x = 0, y = 0;
};

struct Packing {
    int pageSize = 0;
    int pageCount = 0;
    std::vector<PackedRect> rects;  // in input order
};

// Packs rectangles (width, height >= 1, each at most maxPageSize) into square pages of one side, keeping
// `gutter` empty texels between any two. Deterministic (atlas_pack.cpp).
Packing packRectangles(const std::vector<glm::ivec2>& sizes, int maxPageSize, int gutter);

}  // namespace foldvr::atlas_detail
