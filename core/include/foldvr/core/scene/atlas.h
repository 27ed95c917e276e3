#pragma once
// Atlas A (docs/pipeline.md "Step 1"): a unique surface parameterisation of the whole scene, like a lightmap UV set, so
// that per-surface layers (feature intensity f, geometric detail g) can be stored once per texel and sampled by a
// renderer as a texture. The scene's own UVs repeat and overlap, so they are not used.
//
// Layout, in four steps (one source file each):
//  1. Charts (atlas_charts.cpp): vertices welded by position; triangles flood-filled across shared edges while
//     their normal stays within `chartNormalConeDegrees` of the chart's seed triangle; each chart projected
//     orthographically onto the plane of its seed normal, in metres. The cone bounds the projection's stretch:
//     l metres of surface map to between l cos(cone) texelsPerMetre and l texelsPerMetre texels, and no
//     triangle flips.
//     A chart can still overlap itself in its plane (a spiral ramp, a panel in front of a wall facing the same
//     way): a triangle covering a texel centre already inside an earlier triangle more than a texel away in 3D
//     is moved to a further chart of the same plane, repeatedly, until no chart overlaps itself.
//  2. Rasterisation (atlas_raster.cpp) at `texelsPerMetre`: a texel whose centre lies inside a chart triangle is
//     "covered" by it. Texels whose centre lies within sqrt(2) texels of a chart triangle ("dilation") snap to
//     the nearest triangle of that chart, with clamped barycentrics (the nearest point on it), so bilinear
//     sampling anywhere inside a triangle only reads texels of its own chart that hold valid data.
//     At least one texel per triangle: a triangle that covers no texel centre at the chart's density (a tiny or
//     degenerate triangle) is moved out of its chart into a chart of its own, one texel large, whose three
//     corners all map to that texel's centre (value constant over the triangle). Raising the density of a
//     whole chart instead would multiply the texels of dense props (statues of 100k triangles) for little gain,
//     and slivers would still miss texel centres.
//     A chart too large for a page at that density is rasterised at the highest density that fits (a warning).
//  3. Packing (atlas_pack.cpp) of each chart's bounding rectangle into square pages with `gutter` empty texels
//     between the rectangles: a deterministic shelf packer. The page side, a multiple of 64, grows from
//     sqrt(1.25 x total rectangle area) until every chart fits on one page; past maxPageSize, several pages.
//  4. Blur (atlas_blur.cpp): a chart-respecting Gaussian over a float layer.
//
// Texel addressing: texel (x, y) of page p has index p * pageSize^2 + y * pageSize + x; its centre is at
// page UV ((x + 0.5) / pageSize, (y + 0.5) / pageSize). Uploading a page's rows in order y = 0, 1, ... to a GL
// texture gives exactly this mapping. Sample with CLAMP_TO_EDGE (pages have no gutter at their border).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace foldvr {

struct Scene;
class Context;

struct AtlasOptions {
    double texelsPerMetre = 10.0;  // texels per metre of surface, (0, 10^4]; BakeParameters::atlasTexelsPerMetre
    int maxPageSize = 4096;        // texels, side of the largest square page [16, 16384]; GL's usual texture limit
    // Empty texels between two charts [0, 64]. At least 2 keeps mipmap level 1 and filtering round-off from mixing
    // charts; bilinear sampling inside triangles never reaches past the dilation ring even with 0.
    int gutter = 2;
    // Degrees (0, 90): a chart's triangles face within this angle of its seed. 30 keeps the projection's worst
    // stretch at 1 / cos(30) = 1.15 while letting gently curved walls (pipes, arches) form charts of a few
    // triangles rather than one each.
    double chartNormalConeDegrees = 30.0;
};

struct Atlas {
    int pageSize = 0;   // texels, side of every page (0 for an empty scene)
    int pageCount = 0;  // pages; every per-texel array has pageCount * pageSize^2 entries
    std::vector<std::int32_t> texelTriangle;    // scene triangle index (index / 3 into Scene::indices), -1 = empty
    std::vector<glm::vec2> texelBarycentric;    // (b1, b2) of the sample point; b0 = 1 - b1 - b2; all in [0, 1]
    std::vector<std::int32_t> texelChart;       // chart id, -1 = empty (gutter or unused)
    std::vector<glm::vec3> cornerUv;            // per triangle corner, cornerUv[3 t + k]: (u, v) in [0, 1], page
    std::vector<std::int32_t> triangleChart;    // per triangle, its chart id (every triangle has one)
    size_t chartCount = 0;         // charts, ids 0 .. chartCount - 1
    size_t singleTexelCharts = 0;  // of them, charts of one tiny or degenerate triangle and one texel
    size_t coveredTexels = 0;      // texels whose centre lies inside their triangle (or a single-texel chart's)
    size_t usedTexels = 0;         // non-empty texels: covered plus dilation
    double texelsPerMetre = 0.0;   // the density asked for (charts larger than a page are scaled down to fit)

    size_t texelIndex(int page, int x, int y) const {
        return (size_t(page) * size_t(pageSize) + size_t(y)) * size_t(pageSize) + size_t(x);
    }
    // World position (metres) of a non-empty texel's sample point: its triangle at its barycentrics. It lies on
    // the triangle (dilated texels give the nearest point of their triangle).
    glm::vec3 texelPosition(const Scene& scene, size_t texel) const;
};

// Builds the atlas of every triangle of `scene`. Logs a summary through `context`, polls it for cancellation
// (throws Cancelled) and reports progress. Throws InputError for options outside their limits. Deterministic:
// the same scene and options give the same atlas.
Atlas buildAtlas(const Scene& scene, const AtlasOptions& options, Context& context);

// Blurs `layer` (one float per texel, pageCount * pageSize^2) in place with a 5x5 Gaussian of `sigmaTexels`
// (BakeParameters::blurSigma, (0, 100]) that only averages texels of the same chart: the weights are renormalised
// over the same-chart texels of the window, so values never leak into a chart that merely lies next to it in the
// texture. Empty texels are left as they are. Limitation: a surface cut into several charts is not blurred
// across its chart seams. Runs on several threads over rows.
void blurWithinCharts(const Atlas& atlas, std::vector<float>& layer, double sigmaTexels);

}  // namespace foldvr
