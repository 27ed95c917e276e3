// Builds the Step 3 data once per folding (redirection.h): the face copies with their home quads and mapped
// positions (the global step), the feature buffer TB (the top view of f and its local maxima), and per copy the
// map and its Jacobian at the local maximum, in the copy's home region.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <thread>
#include <tuple>
#include <utility>

#include <glm/geometric.hpp>

#include "foldvr/core/features/feature_bake.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/redirection/home_candidates.h"
#include "foldvr/core/redirection/mesh_search_cache.h"
#include "foldvr/core/redirection/redirection.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/errors.h"
#include "foldvr/runtime/quad_mesh.h"

namespace foldvr {

namespace {

// Metres beyond M's bounds that TB covers on top of the local-maximum window: walls and props stand beside the
// walkable floor, and their texels must see the whole window around them.
constexpr double kBufferWallMargin = 2.0;
// Items per block of parallel work: large enough that starting threads costs little, small enough for progress
// and cancellation to stay responsive (a block of map calls takes milliseconds).
constexpr size_t kBlock = 1 << 14;

// Runs fn(i) for i in [0, n) on all cores, in rounds of blocks; between rounds it reports progress and polls for
// cancellation on the calling thread. fn writes only to slot i of its outputs, so the result is deterministic.
void parallelFor(size_t n, Context& context, const std::string& stage, const std::function<void(size_t)>& fn) {
    const size_t threads = std::max<size_t>(1, std::thread::hardware_concurrency());
    const size_t round = threads * kBlock;
    for (size_t begin = 0; begin < n; begin += round) {
        context.throwIfCancelled();
        const size_t end = std::min(n, begin + round);
        std::vector<std::thread> pool;
        for (size_t b = begin; b < end; b += kBlock)
            pool.emplace_back([&, b] {
                for (size_t i = b, e = std::min(end, b + kBlock); i < e; ++i) fn(i);
            });
        for (auto& t : pool) t.join();
        context.progress(stage, end, n);
    }
}

glm::dvec2 topView(const glm::vec3& p) { return {p.x, p.z}; }

// One drawn copy of a scene triangle.
struct Copy {
    int home;
    int range;
    std::uint32_t triangle;
    float offMesh;  // metres from the triangle's centroid to the home quad
};

// The fixed homes of one triangle. Rule: the quad nearest to its centroid c (the home map() would use for c); then,
// for each vertex in order, the quad nearest to it, unless that quad already lies in the region of an earlier home
// (the centroid's region for the first, the vertex's own region for the others). So a triangle spanning a thin
// wall between two corridors, whose vertices have nearest quads on both sides in regions not joined near it, is
// drawn once per side; a triangle whose vertices all fall into one region (the usual case) is drawn once.
// `nearest[k]`: map.nearestQuad(corners[k]), shared by the triangles around a vertex, so found once per vertex.
// Then (buildCopies) the homes of the centroid's cell that place it elsewhere (NearbyHomeCells,
// addHomesPlacedElsewhere: the other arm of a U, the other leg of a corner, a path beside a hall), docs/method.md
// "Homes chosen per frame". All of it but that last choice reads M alone (PiecesOnM).
std::vector<int> fixedHomes(const BezierMap& map, const glm::dvec2 corners[3], const int nearest[3]) {
    const glm::dvec2 c = (corners[0] + corners[1] + corners[2]) / 3.0;
    std::vector<int> homes{map.nearestQuad(c)};
    std::vector<glm::dvec2> regionPoints{c};  // whose region each home stands for: homes[i] is nearest to it
    const auto addUnlessKnown = [&](int quad, glm::dvec2 point) {
        if (std::find(homes.begin(), homes.end(), quad) != homes.end()) return;
        for (size_t r = 0; r < homes.size(); ++r)
            if (map.regionHas(homes[r], regionPoints[r], quad)) return;
        homes.push_back(quad);
        regionPoints.push_back(point);
    };
    for (int k = 0; k < 3; ++k) addUnlessKnown(nearest[k], corners[k]);
    return homes;
}

glm::dvec2 centroidOf(const TessellatedTriangles& mesh, std::uint32_t t) {
    return (topView(mesh.vertices[mesh.indices[3 * t]].position) + topView(mesh.vertices[mesh.indices[3 * t + 1]].position) +
            topView(mesh.vertices[mesh.indices[3 * t + 2]].position)) / 3.0;
}

// The scene cut at maxEdge and each piece's homes as far as M decides them. homeRadius: how far from a piece its
// nearby homes are sought (homeSearchRadius); 0 keeps the fixed homes.
PiecesOnM piecesOnM(const Scene& scene, const BezierMap& map, double maxEdge, double homeRadius, Context& context) {
    PiecesOnM pieces;
    pieces.mesh = tessellateForRedirection(scene, maxEdge);
    const TessellatedTriangles& mesh = pieces.mesh;
    std::vector<int> nearestOfVertex(mesh.vertices.size());
    parallelFor(mesh.vertices.size(), context, "redirect: homes", [&](size_t v) {
        nearestOfVertex[v] = map.nearestQuad(topView(mesh.vertices[v].position));
    });
    // Cells of half the tessellation's edge limit (about half a quad): a cell centre's homes are its pieces'.
    NearbyHomeCells near;
    if (homeRadius > 0.0) {
        std::vector<glm::dvec2> centroids(mesh.rangeOfTriangle.size());
        for (std::uint32_t t = 0; t < centroids.size(); ++t) centroids[t] = centroidOf(mesh, t);
        near = NearbyHomeCells(map, centroids, homeRadius, 0.5 * maxEdge, [&](size_t n, const std::function<void(size_t)>& fn) {
            parallelFor(n, context, "redirect: homes near", fn);
        });
    }
    const size_t n = mesh.rangeOfTriangle.size();
    pieces.fixedHomes.resize(n);
    pieces.nearbyHomes.resize(n);
    parallelFor(n, context, "redirect: homes", [&](size_t t) {
        glm::dvec2 corners[3];
        int nearest[3];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = mesh.indices[3 * t + k];
            corners[k] = topView(mesh.vertices[v].position);
            nearest[k] = nearestOfVertex[v];
        }
        pieces.fixedHomes[t] = fixedHomes(map, corners, nearest);
        const glm::dvec2 c = centroidOf(mesh, std::uint32_t(t));
        pieces.nearbyHomes[t] = descendedCandidates(map, c, near.at(c));
    });
    return pieces;
}

// Fills out.vertices, out.batches and out.homeChoices; anchors[i] = BezierMap::mapFromQuad(home, p) of vertex i, the
// quad whose piece of the map vertex i follows (attachLocalMaxima maps p_max with it).
void buildCopies(const PiecesOnM& pieces, const QuadMesh& navmesh, const BezierMap& map, RedirectedScene& out, std::vector<int>& anchors,
                 Context& context, MeshSearchCache* blends) {
    const TessellatedTriangles& mesh = pieces.mesh;
    // Triangles in range order (tessellateForRedirection keeps it), with their range.
    std::vector<std::pair<std::uint32_t, int>> triangles(mesh.rangeOfTriangle.size());
    for (size_t t = 0; t < triangles.size(); ++t) triangles[t] = {std::uint32_t(t), mesh.rangeOfTriangle[t]};
    struct Homes {
        std::vector<int> quads;
        size_t fixed = 0;  // the first `fixed` are the paper's (nearest, thin-wall sides); the rest nearby homes
    };
    std::vector<Homes> homes(triangles.size());
    parallelFor(triangles.size(), context, "redirect: homes elsewhere", [&](size_t t) {
        homes[t].quads = pieces.fixedHomes[t];
        homes[t].fixed = homes[t].quads.size();
        addHomesPlacedElsewhere(map, centroidOf(mesh, std::uint32_t(t)), pieces.nearbyHomes[t], homes[t].quads);
    });
    std::vector<Copy> copies;
    for (size_t i = 0; i < triangles.size(); ++i) {
        const std::vector<int>& quads = homes[i].quads;
        if (quads.size() > 1) ++out.copiedFaces;
        const std::uint32_t t = triangles[i].first;
        const glm::dvec2 c = centroidOf(mesh, t);
        for (const int h : quads) copies.push_back({h, triangles[i].second, t, quads.size() > 1 ? float(map.distanceTo(h, c)) : 0.0f});
    }
    std::sort(copies.begin(), copies.end(), [](const Copy& a, const Copy& b) {
        return std::tie(a.home, a.range, a.triangle) < std::tie(b.home, b.range, b.triangle);
    });
    // The groups of one piece's copies, in piece order, each in its homes' order (the fixed ones first); the copies
    // themselves are sorted by home for the batches.
    std::vector<std::vector<std::uint32_t>> copiesOfPiece(mesh.rangeOfTriangle.size());
    for (size_t i = 0; i < copies.size(); ++i) copiesOfPiece[copies[i].triangle].push_back(std::uint32_t(i));
    HomeChoices& choices = out.homeChoices;
    for (size_t t = 0; t < copiesOfPiece.size(); ++t) {
        const std::vector<std::uint32_t>& group = copiesOfPiece[t];
        if (group.size() < 2) continue;
        for (const int h : homes[t].quads) {
            const auto i = *std::find_if(group.begin(), group.end(), [&](std::uint32_t c) { return copies[c].home == h; });
            choices.copy.push_back(i);
            choices.home.push_back(h);
            choices.offMesh.push_back(copies[i].offMesh);
        }
        choices.start.push_back(std::uint32_t(choices.copy.size()));
        choices.fixed.push_back(std::uint32_t(homes[t].fixed));
    }
    out.vertices.resize(copies.size() * 3);
    out.sourceTriangle.resize(copies.size());
    for (size_t i = 0; i < copies.size(); ++i) out.sourceTriangle[i] = mesh.sceneTriangleOfTriangle[copies[i].triangle];
    anchors.assign(out.vertices.size(), 0);
    // The map depends on the vertex and the home only, and a vertex is a corner of several triangles of one home:
    // each distinct (home, vertex) is mapped once.
    std::vector<std::pair<int, std::uint32_t>> keys(out.vertices.size());
    for (size_t i = 0; i < copies.size(); ++i)
        for (int k = 0; k < 3; ++k) keys[3 * i + size_t(k)] = {copies[i].home, mesh.indices[3 * copies[i].triangle + k]};
    std::vector<std::pair<int, std::uint32_t>> unique(keys);
    std::sort(unique.begin(), unique.end());
    unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
    std::vector<int> anchorOf(unique.size());
    std::vector<glm::vec2> mappedOf(unique.size());
    parallelFor(unique.size(), context, "redirect: global map", [&](size_t u) {
        const glm::dvec2 p = topView(mesh.vertices[unique[u].second].position);
        if (blends) {
            mappedOf[u] = glm::vec2(blends->mapFrom(map, unique[u].first, p, anchorOf[u]));
            return;
        }
        anchorOf[u] = map.mapFromQuad(unique[u].first, p);
        mappedOf[u] = glm::vec2(map.mapAtNearest(anchorOf[u], p));  // == mapFrom(home, p)
    });
    for (size_t i = 0; i < out.vertices.size(); ++i) {
        const size_t u = size_t(std::lower_bound(unique.begin(), unique.end(), keys[i]) - unique.begin());
        const SceneVertex& v = mesh.vertices[keys[i].second];
        RedirectedVertex& rv = out.vertices[i];
        rv.position = v.position;
        rv.uv = v.uv;
        anchors[i] = anchorOf[u];
        rv.mapped = mappedOf[u];
        setFogCoordinates(rv, navmesh.corners(keys[i].first));
    }
    for (size_t i = 0; i < copies.size(); ++i) {
        if (out.batches.empty() || out.batches.back().homeQuad != copies[i].home ||
            out.batches.back().range != copies[i].range)
            out.batches.push_back({std::uint32_t(3 * i), 0, copies[i].range, copies[i].home});
        out.batches.back().vertexCount += 3;
    }
}

}  // namespace

FeatureBuffer buildFeatureBuffer(const Scene& scene, const NavMesh& navmesh, const Atlas& atlas, const FeatureMap& featureMap,
                                 const RenderParameters& parameters, Context& context) {
    FeatureBuffer tb;
    if (parameters.featureBufferTexelsPerMetre <= 0.0 || parameters.rMax <= parameters.rMin)
        throw InputError("", "feature buffer: needs featureBufferTexelsPerMetre > 0 and rMax > rMin");
    glm::dvec2 lo, hi;
    navmesh.bounds(lo, hi);
    const double margin = parameters.localMaxWindow + kBufferWallMargin;
    tb.texelSize = 1.0 / parameters.featureBufferTexelsPerMetre;
    tb.origin = lo - margin;
    tb.width = std::max(1, int(std::ceil((hi.x - lo.x + 2 * margin) / tb.texelSize)));
    tb.height = std::max(1, int(std::ceil((hi.y - lo.y + 2 * margin) / tb.texelSize)));
    const size_t n = size_t(tb.width) * size_t(tb.height);

    // Top view of f: the maximum over the atlas texels whose sample point falls in the TB texel ("the VE rendered
    // from above textured with A"). An atlas texel stands for a square of surface 1 / texelsPerMetre wide, turned
    // in the top view by its chart's projection, so it is splatted onto every TB texel whose centre lies in the
    // axis-aligned square of half-side sqrt(1/2) / texelsPerMetre around its point (bounding any turn); without
    // this, a floor sampled at 10 texels/m would leave holes (density 0) in a 20 texels/m buffer. Empty TB texels stay below
    // any f (which is >= 0), so a window's maximum prefers real surface.
    constexpr float kEmpty = -1.0f;
    std::vector<float> top(n, kEmpty);
    const double splatHalf = atlas.texelsPerMetre > 0.0 ? std::sqrt(0.5) / atlas.texelsPerMetre : 0.0;
    for (size_t t = 0; t < atlas.texelTriangle.size(); ++t) {
        if (atlas.texelTriangle[t] < 0) continue;
        if ((t & 0xFFFFF) == 0) context.throwIfCancelled();
        const float f = featureMap.f[t];
        const glm::dvec2 p = topView(atlas.texelPosition(scene, t));
        auto column = [&](double x) { return (x - tb.origin.x) / tb.texelSize - 0.5; };  // texel whose centre is x
        auto row = [&](double z) { return (z - tb.origin.y) / tb.texelSize - 0.5; };
        int x0 = int(std::ceil(column(p.x - splatHalf))), x1 = int(std::floor(column(p.x + splatHalf)));
        int y0 = int(std::ceil(row(p.y - splatHalf))), y1 = int(std::floor(row(p.y + splatHalf)));
        if (x0 > x1 || y0 > y1) {  // the square holds no texel centre: the texel containing p
            const size_t own = tb.texelAt(p);
            x0 = x1 = int(own % size_t(tb.width));
            y0 = y1 = int(own / size_t(tb.width));
        }
        x0 = std::max(x0, 0), y0 = std::max(y0, 0);
        x1 = std::min(x1, tb.width - 1), y1 = std::min(y1, tb.height - 1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                float& cell = top[size_t(y) * size_t(tb.width) + size_t(x)];
                cell = std::max(cell, f);
            }
    }
    context.progress("redirect: feature buffer", 1, 2);
    tb.topView = std::move(top);
    completeFeatureBuffer(tb, parameters);
    context.progress("redirect: feature buffer", 2, 2);
    return tb;
}

void mapLocalMaxima(FeatureBuffer& tb, const BezierMap& map, Context& context) {
    const size_t n = tb.localMax.size();
    // The map at each distinct p_max only (neighbouring texels mostly share their local maximum), in p_max's own
    // region; the vertices get their own (attachLocalMaxima).
    std::vector<size_t> maxTexel(n);
    for (size_t i = 0; i < n; ++i) maxTexel[i] = tb.texelAt(glm::dvec2(tb.localMax[i]));
    std::vector<size_t> unique(maxTexel);
    std::sort(unique.begin(), unique.end());
    unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
    std::vector<glm::vec2> mappedU(unique.size());
    std::vector<glm::vec4> jacobianU(unique.size());
    parallelFor(unique.size(), context, "redirect: local maxima", [&](size_t i) {
        const glm::dvec2 p = tb.origin + tb.texelSize * glm::dvec2(double(unique[i] % size_t(tb.width)) + 0.5, double(unique[i] / size_t(tb.width)) + 0.5);
        mappedU[i] = glm::vec2(map.map(p));
        const glm::dmat2 j = map.jacobian(p);
        jacobianU[i] = glm::vec4(j[0][0], j[0][1], j[1][0], j[1][1]);
    });
    tb.localMaxMapped.resize(n);
    tb.jacobian.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const size_t u = size_t(std::lower_bound(unique.begin(), unique.end(), maxTexel[i]) - unique.begin());
        tb.localMaxMapped[i] = mappedU[u];
        tb.jacobian[i] = jacobianU[u];
    }
}

namespace {

// Per vertex copy, p'_max and J in the piece of the map the vertex follows: mapFrom(anchor, .) with anchor =
// mapFromQuad(home, p), not mapFrom(home, .), which can switch to another region between p and p_max where the
// home quad is far from p (a face copied across a thin wall), and put p'_max metres away from p' (the refinement
// then moved vertices by up to 7 m on the sample project). Computed once per distinct (anchor quad, p_max texel).
void attachLocalMaxima(const BezierMap& map, const std::vector<int>& anchors, RedirectedScene& out, Context& context) {
    const FeatureBuffer& tb = out.featureBuffer;
    if (tb.width <= 0 || tb.height <= 0) return;
    // (anchor quad, texel of p_max); p_max as the vertex program reads it: TB's localMax at the vertex's texel.
    std::vector<std::pair<int, size_t>> keys(out.vertices.size());
    std::vector<glm::vec2> pMaxOf(out.vertices.size());
    for (size_t i = 0; i < out.vertices.size(); ++i) {
        const RedirectedVertex& v = out.vertices[i];
        pMaxOf[i] = tb.localMax[tb.texelAt({v.position.x, v.position.z})];
        keys[i] = {anchors[i], tb.texelAt(glm::dvec2(pMaxOf[i]))};
    }
    std::vector<std::pair<int, size_t>> unique(keys);
    std::sort(unique.begin(), unique.end());
    unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
    auto slot = [&](size_t i) {
        return size_t(std::lower_bound(unique.begin(), unique.end(), keys[i]) - unique.begin());
    };
    std::vector<glm::vec2> pMaxU(unique.size());  // equal texels of p_max hold one p_max
    for (size_t i = 0; i < keys.size(); ++i) pMaxU[slot(i)] = pMaxOf[i];
    std::vector<glm::vec2> mappedU(unique.size());
    std::vector<glm::vec4> jacobianU(unique.size());
    std::vector<LocalMaxFrame> frames(unique.size());
    parallelFor(unique.size(), context, "redirect: local maxima per copy",
                [&](size_t i) { frames[i] = localMaxFrame(map, unique[i].first, glm::dvec2(pMaxU[i])); });
    for (size_t i = 0; i < out.vertices.size(); ++i) {
        RedirectedVertex& v = out.vertices[i];
        const LocalMaxFrame& frame = frames[slot(i)];
        v.localMaxMapped = frame.mapped;
        v.jacobian = frame.jacobian;
        if (acrossSeam({v.position.x, v.position.z}, glm::dvec2(v.mapped), glm::dvec2(pMaxOf[i]), frame)) {
            v.jacobian = glm::vec4(0.0f);  // no local rigid frame: the vertex program keeps the vertex at p'
            ++out.seamVertices;
        }
    }
}

}  // namespace

RedirectedScene buildRedirectedScene(const Scene& scene, const QuadMesh& navmesh, const BezierMap& map, FeatureBuffer featureBuffer,
                                     const RenderParameters& parameters, Context& context, MeshSearchCache* blends) {
    RedirectedScene out;
    std::vector<int> anchors;
    out.sceneTriangles = scene.triangleCount();
    out.maxEdgeLength = maxTessellationEdge(navmesh);
    {
        const double homeRadius = homeSearchRadius(navmesh, parameters);
        const auto make = [&] { return piecesOnM(scene, map, out.maxEdgeLength, homeRadius, context); };
        std::optional<PiecesOnM> own;
        const PiecesOnM& pieces = blends ? blends->pieces(map, scene, out.maxEdgeLength, homeRadius, make) : own.emplace(make());
        const TessellatedTriangles& mesh = pieces.mesh;
        out.tessellatedTriangles = mesh.rangeOfTriangle.size();
        if (mesh.capped > 0)
            context.warn("redirection: " + std::to_string(mesh.capped) + " triangles need more than " +
                            std::to_string(kMaxTessellationPieces) + " pieces and keep longer edges");
        buildCopies(pieces, navmesh, map, out, anchors, context, blends);
    }
    out.featureBuffer = std::move(featureBuffer);
    attachLocalMaxima(map, anchors, out, context);
    std::ostringstream s;
    s << "redirection: " << scene.triangleCount() << " triangles, " << out.tessellatedTriangles << " after cutting edges over "
      << out.maxEdgeLength << " m, " << out.vertices.size() / 3 << " drawn ("
      << out.copiedFaces << " copied), " << out.seamVertices << " vertices with p_max across a seam, " << out.batches.size() << " batches; feature buffer "
      << out.featureBuffer.width << " x " << out.featureBuffer.height;
    context.info(s.str());
    return out;
}

RedirectedScene buildRedirectedScene(const Scene& scene, const NavMesh& navmesh, const BezierMap& map, const Atlas& atlas,
                                     const FeatureMap& featureMap, const RenderParameters& parameters, Context& context,
                                     MeshSearchCache* blends) {
    if (featureMap.f.size() != atlas.texelTriangle.size())
        throw InputError("", "redirection: the feature map does not match the atlas (" + std::to_string(featureMap.f.size()) +
                                 " vs " + std::to_string(atlas.texelTriangle.size()) + " texels)");
    return buildRedirectedScene(scene, navmesh.quadMesh(), map, buildFeatureBuffer(scene, navmesh, atlas, featureMap, parameters, context),
                                parameters, context, blends);
}

}  // namespace foldvr
