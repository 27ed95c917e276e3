#pragma once
// The searches over M's quads that depend on M alone, found once for every folding of one M that `foldvr evaluate`
// scores (six): the map beyond M (BezierMap::blendFrom: a point's region and its blend; each folding then adds only
// its patches and rigid frames, BezierMap::mapBlended, bit for bit what mapFrom gives), and the redirected scene's
// pieces with their homes as far as M decides them (PiecesOnM). Those searches were most of the redirected scene's
// build and of delta_g. Thread-safe (the stages map in parallel); bounded: past kMaxEntries points are mapped
// without being kept.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <unordered_map>

#include <glm/vec2.hpp>

#include "foldvr/core/redirection/redirection.h"
#include "foldvr/runtime/bezier_map.h"

namespace foldvr {

// A top-view point by its exact coordinates and the home quad it is mapped from: what the map's caches key by
// (this one, and delta_g's per block of triangles), so a hit returns what mapping it again would.
struct PointHome {
    double x, z;
    int home;
    bool operator==(const PointHome& o) const { return x == o.x && z == o.z && home == o.home; }
};
struct PointHomeHash {
    size_t operator()(const PointHome& k) const;
};

// The scene cut for redirection (tessellateForRedirection) and each piece's homes as far as M alone decides them:
// its fixed homes (the nearest first) and its nearby homes moved to its own part of M (descendedCandidates), of
// which a folding keeps those its frames place elsewhere (addHomesPlacedElsewhere). redirected_scene.cpp fills it.
struct PiecesOnM {
    TessellatedTriangles mesh;
    std::vector<std::vector<int>> fixedHomes, nearbyHomes;  // per piece
};

class MeshSearchCache {
public:
    // About 0.6 GB at the most (a point and its blend take about 150 bytes).
    static constexpr size_t kMaxEntries = size_t(1) << 22;

    // map.mapFrom(home, p); `map` must be a folding of the M the cache was first used with (checked).
    glm::dvec2 mapFrom(const BezierMap& map, int home, glm::dvec2 p);
    // map.mapFromQuad(home, p) and map.mapFrom(home, p) together (the redirected scene's global step needs both).
    glm::dvec2 mapFrom(const BezierMap& map, int home, glm::dvec2 p, int& nearest);

    // The pieces of `scene` cut at `maxEdge` with homes sought within `homeRadius`: made by `make` the first time,
    // the same object after (a call for another scene object or other settings makes them anew); `map` must be a
    // folding of the cache's M (checked).
    const PiecesOnM& pieces(const BezierMap& map, const Scene& scene, double maxEdge, double homeRadius,
                            const std::function<PiecesOnM()>& make);

private:
    std::mutex piecesMutex_;
    struct PiecesKey {
        const Scene* scene = nullptr;
        size_t triangles = 0;
        double maxEdge = 0.0, homeRadius = 0.0;
        bool operator==(const PiecesKey&) const = default;
    } piecesKey_;
    std::unique_ptr<PiecesOnM> pieces_;
    struct Shard {
        std::mutex mutex;
        std::unordered_map<PointHome, BezierMap::Blend, PointHomeHash> blends;
    };
    void checkMesh(const BezierMap& map);

    static constexpr size_t kShards = 64;
    std::array<Shard, kShards> shards_;
    std::mutex meshMutex_;
    std::uint64_t meshFingerprint_ = 0;  // of M's quads (their M nets); 0 until first used
    std::atomic<size_t> entries_{0};
    std::atomic<const BezierMap*> checked_{nullptr};  // the map checked last
};

}  // namespace foldvr
