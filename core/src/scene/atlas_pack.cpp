// Atlas step 3: packing the charts into square pages, and the assembly of the whole atlas (atlas.h).
//
// A shelf packer (rectangles sorted by height, laid left to right in rows) is enough here: at 10 texels per
// metre most charts are small and nearly square, single-texel charts of dense props are all 1 x 1 and fill
// their shelves exactly, and the large charts of architecture are rectangles (the plane basis aligns them with
// walls and floors). Wasted area is the ragged end of each shelf plus the height steps between rectangles of a
// shelf, typically 10-30 %, which costs memory only, not sampling quality.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

#include "atlas_internal.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace atlas_detail {
namespace {

// Texels: page sides are rounded up to this, a common texture alignment that keeps rows of 4-byte texels
// 256-byte aligned.
constexpr int kPageSideStep = 64;
// The first page side tried is sqrt(area of all rectangles with gutters * this): a shelf packer rarely wastes
// more than 25 %; when it does not fit, the side grows by kPageGrowth until the maximum page size is reached.
constexpr double kPackingSlack = 1.25;
constexpr double kPageGrowth = 1.125;

int roundUpToStep(double side) { return int(std::ceil(side / kPageSideStep)) * kPageSideStep; }

// Shelf packing of `order` (sorted by height) at page side `side`; returns the page count.
int packShelves(const std::vector<glm::ivec2>& sizes, const std::vector<size_t>& order, int side, int gutter,
                std::vector<PackedRect>& rects) {
    int page = 0, x = 0, y = 0, shelfHeight = 0;
    for (size_t i : order) {
        const glm::ivec2 s = sizes[i];
        if (x > 0 && x + s.x > side) {  // next shelf
            y += shelfHeight + gutter;
            x = 0;
            shelfHeight = 0;
        }
        if (y + s.y > side) {  // next page
            ++page;
            x = y = shelfHeight = 0;
        }
        rects[i] = {page, x, y};
        x += s.x + gutter;
        shelfHeight = std::max(shelfHeight, s.y);
    }
    return sizes.empty() ? 0 : page + 1;
}

}  // namespace

Packing packRectangles(const std::vector<glm::ivec2>& sizes, int maxPageSize, int gutter) {
    Packing packing;
    packing.rects.resize(sizes.size());
    if (sizes.empty()) return packing;
    double area = 0.0;
    int largest = 0;
    for (const glm::ivec2& s : sizes) {
        FOLDVR_CHECK(s.x >= 1 && s.y >= 1 && s.x <= maxPageSize && s.y <= maxPageSize, "atlas rectangle size");
        area += double(s.x + gutter) * double(s.y + gutter);
        largest = std::max({largest, s.x, s.y});
    }
    std::vector<size_t> order(sizes.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return sizes[a].y != sizes[b].y ? sizes[a].y > sizes[b].y : sizes[a].x > sizes[b].x;
    });
    int side = std::min(maxPageSize, std::max(roundUpToStep(largest), roundUpToStep(std::sqrt(area * kPackingSlack))));
    for (;;) {
        packing.pageCount = packShelves(sizes, order, side, gutter, packing.rects);
        packing.pageSize = side;
        if (packing.pageCount == 1 || side >= maxPageSize) break;
        side = std::min(maxPageSize, roundUpToStep(side * kPageGrowth));
    }
    return packing;
}

}  // namespace atlas_detail

using namespace atlas_detail;

namespace {

// Texels: a chart's cropped raster is at most its projected extent plus this (dilation on both sides, round-up).
constexpr double kRasterMargin = 4.0;

void validate(const AtlasOptions& o) {
    auto bad = [](const std::string& what) { throw InputError("", "atlas: " + what); };
    if (!(o.texelsPerMetre > 0.0 && o.texelsPerMetre <= 1e4)) bad("texels per metre must be in (0, 10000]");
    if (o.maxPageSize < 16 || o.maxPageSize > 16384) bad("maximum page size must be in [16, 16384] texels");
    if (o.gutter < 0 || o.gutter > 64) bad("gutter must be in [0, 64] texels");
    if (!(o.chartNormalConeDegrees > 0.0 && o.chartNormalConeDegrees < 90.0)) bad("chart normal cone must be in (0, 90) degrees");
}

struct RasterisedCharts {
    std::vector<ChartRaster> rasters;  // per geometric chart, then the pieces split off it, in chart order
    std::vector<std::int32_t> orphans; // triangles that get a single-texel chart, ascending
    size_t scaledDown = 0, splitOff = 0;
};

RasterisedCharts rasteriseAll(const Scene& scene, const ChartSet& charts, const AtlasOptions& options, Context& context) {
    const size_t count = charts.chartCount();
    RasterisedCharts out;
    std::vector<std::vector<ChartRaster>> rasters(count);
    std::vector<std::vector<std::int32_t>> orphans(count);
    std::vector<char> scaled(count, 0);
    std::atomic<size_t> next{0};
    std::atomic<bool> stop{false};
    auto work = [&]() {
        std::vector<std::int32_t> triangles, overlapping;
        while (!stop) {
            const size_t c = next.fetch_add(1);
            if (c >= count) break;
            if (context.cancelRequested()) stop = true;
            triangles.assign(charts.chartTriangles.begin() + charts.chartStart[c],
                             charts.chartTriangles.begin() + charts.chartStart[c + 1]);
            double scale = options.texelsPerMetre;
            const glm::dvec2 extent = projectedExtent(scene, triangles, charts.chartNormal[c]);
            const double longest = std::max(extent.x, extent.y);
            // A chart larger than a page: its density is lowered so that it fits (warned below).
            if (longest * scale + kRasterMargin > options.maxPageSize) {
                scale = (options.maxPageSize - kRasterMargin) / longest;
                scaled[c] = 1;
            }
            // Triangles overlapping earlier ones in the plane form further charts until none is left (each
            // round keeps at least its first triangle).
            while (!triangles.empty()) {
                overlapping.clear();
                rasters[c].push_back(rasteriseChart(scene, triangles, charts.chartNormal[c], scale, orphans[c], overlapping));
                triangles.swap(overlapping);
            }
        }
    };
    // Charts are independent; each worker writes only its charts' slots, so the result does not depend on the
    // thread count or timing.
    const unsigned threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (unsigned i = 1; i < threads; ++i) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    context.throwIfCancelled();
    for (size_t c = 0; c < count; ++c) {
        out.orphans.insert(out.orphans.end(), orphans[c].begin(), orphans[c].end());
        out.scaledDown += scaled[c];
        out.splitOff += rasters[c].size() - 1;
        for (ChartRaster& r : rasters[c]) out.rasters.push_back(std::move(r));
    }
    std::sort(out.orphans.begin(), out.orphans.end());
    return out;
}

}  // namespace

glm::vec3 Atlas::texelPosition(const Scene& scene, size_t texel) const {
    const std::int32_t t = texelTriangle[texel];
    FOLDVR_CHECK(t >= 0, "texelPosition of an empty texel");
    const glm::vec2 b = texelBarycentric[texel];
    const glm::vec3 p0 = scene.vertices[scene.indices[3 * size_t(t)]].position;
    const glm::vec3 p1 = scene.vertices[scene.indices[3 * size_t(t) + 1]].position;
    const glm::vec3 p2 = scene.vertices[scene.indices[3 * size_t(t) + 2]].position;
    return p0 * (1.0f - b.x - b.y) + p1 * b.x + p2 * b.y;
}

Atlas buildAtlas(const Scene& scene, const AtlasOptions& options, Context& context) {
    validate(options);
    const auto started = std::chrono::steady_clock::now();
    const size_t triangles = scene.triangleCount();
    Atlas atlas;
    atlas.texelsPerMetre = options.texelsPerMetre;
    atlas.triangleChart.assign(triangles, -1);
    atlas.cornerUv.assign(3 * triangles, glm::vec3(0.0f));

    context.progress("atlas charts", 0, 3);
    const ChartSet charts = buildCharts(scene, options.chartNormalConeDegrees);
    context.throwIfCancelled();
    context.progress("atlas rasterise", 1, 3);
    const RasterisedCharts raster = rasteriseAll(scene, charts, options, context);
    context.progress("atlas pack", 2, 3);

    // Final chart ids: the non-empty geometric charts in order, then one per orphan triangle.
    std::vector<const ChartRaster*> kept;
    for (const ChartRaster& r : raster.rasters)
        if (r.width > 0) kept.push_back(&r);
    std::vector<glm::ivec2> sizes;
    sizes.reserve(kept.size() + raster.orphans.size());
    for (const ChartRaster* r : kept) sizes.push_back({r->width, r->height});
    sizes.resize(kept.size() + raster.orphans.size(), glm::ivec2(1, 1));
    const Packing packing = packRectangles(sizes, options.maxPageSize, options.gutter);
    context.throwIfCancelled();

    atlas.pageSize = packing.pageSize;
    atlas.pageCount = packing.pageCount;
    atlas.chartCount = sizes.size();
    atlas.singleTexelCharts = raster.orphans.size();
    const size_t texels = size_t(atlas.pageCount) * size_t(atlas.pageSize) * size_t(atlas.pageSize);
    atlas.texelTriangle.assign(texels, -1);
    atlas.texelChart.assign(texels, -1);
    atlas.texelBarycentric.assign(texels, glm::vec2(0.0f));
    const float inverseSide = atlas.pageSize > 0 ? 1.0f / float(atlas.pageSize) : 0.0f;

    for (size_t c = 0; c < kept.size(); ++c) {
        const ChartRaster& r = *kept[c];
        const PackedRect& at = packing.rects[c];
        for (int y = 0; y < r.height; ++y)
            for (int x = 0; x < r.width; ++x) {
                const size_t from = size_t(y) * r.width + x;
                if (r.triangle[from] < 0) continue;
                const size_t to = atlas.texelIndex(at.page, at.x + x, at.y + y);
                atlas.texelTriangle[to] = r.triangle[from];
                atlas.texelBarycentric[to] = r.barycentric[from];
                atlas.texelChart[to] = std::int32_t(c);
                ++atlas.usedTexels;
            }
        atlas.coveredTexels += r.covered;
        for (size_t k = 0; k < r.triangles.size(); ++k) {
            const size_t t = size_t(r.triangles[k]);
            atlas.triangleChart[t] = std::int32_t(c);
            for (int j = 0; j < 3; ++j) {
                const glm::vec2 p = r.cornerTexel[3 * k + j] + glm::vec2(float(at.x), float(at.y));
                atlas.cornerUv[3 * t + j] = glm::vec3(p * inverseSide, float(at.page));
            }
        }
    }
    for (size_t o = 0; o < raster.orphans.size(); ++o) {
        const size_t chart = kept.size() + o, t = size_t(raster.orphans[o]);
        const PackedRect& at = packing.rects[chart];
        const size_t to = atlas.texelIndex(at.page, at.x, at.y);
        atlas.texelTriangle[to] = std::int32_t(t);
        atlas.texelBarycentric[to] = glm::vec2(1.0f / 3.0f);  // the centroid
        atlas.texelChart[to] = std::int32_t(chart);
        atlas.triangleChart[t] = std::int32_t(chart);
        const glm::vec2 centre = (glm::vec2(float(at.x), float(at.y)) + 0.5f) * inverseSide;
        for (int j = 0; j < 3; ++j) atlas.cornerUv[3 * t + j] = glm::vec3(centre, float(at.page));
        ++atlas.usedTexels;
        ++atlas.coveredTexels;
    }
    context.progress("atlas pack", 3, 3);

    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::ostringstream m;
    m << "atlas: " << triangles << " triangles, " << atlas.chartCount << " charts (" << atlas.singleTexelCharts
      << " of a single texel), " << atlas.pageCount << " page(s) of " << atlas.pageSize << "^2 texels, "
      << atlas.usedTexels << " texels used (" << atlas.coveredTexels << " covered), " << seconds << " s";
    context.info(m.str());
    if (raster.scaledDown > 0)
        context.warn("atlas: " + std::to_string(raster.scaledDown) +
                     " chart(s) larger than a page were stored at a lower density than asked");
    if (raster.splitOff > 0)
        context.info("atlas: " + std::to_string(raster.splitOff) +
                     " chart(s) split off where a chart overlapped itself in its plane (layered panels, spirals)");
    return atlas;
}

}  // namespace foldvr
