// BezierMap: per-quad lookup of the Bezier map inside M, and its extension outside M by blended per-quad frames over
// home regions (docs/pipeline.md "Step 3", Outside M).
//
// Outside M, for q with nearest quad n at distance d > 0, margin m = max(1.5 x median quad size, d):
//   path_f  = min over edge paths n -> f of the largest quad distance on the path (minimax; path_n = d)
//   region  = quads with path_f < d + 2 m                                  (homeRegion)
//   E_f(q)  = patch'_f(c_f) + Rot_f (q - c_f)          c_f: the point of quad f closest to q
//   w_f     = fall((d_f - d) / b) * fall((path_f - d - m) / m),  b = min(d, s / 5),  fall(x) = 1 - 3x^2 + 2x^3 on [0, 1]
//             (s: the median quad size)
//   p'      = sum w_f E_f / sum w_f
// Continuity for a fixed n: d_f, c_f, d and path_f are continuous in q and fall is C1 with zero slope where a quad
// leaves, so quads enter or leave the blend (also by joining through far quads) with zero weight. Where the nearest
// quad changes from n1 to n2, the result is unchanged if path(n1 -> n2) <= d + m (then every path_f is the same from
// either); otherwise n1 and n2 are different regions (a thin wall) and the map may jump there, by design.
// At M's boundary d -> 0: only the quads touching the closest point x keep weight, and there c_f = x so E_f =
// patch'(x), the inside map.
// The distance band b is narrow on purpose: it only has to keep the map continuous where the nearest quad changes.
// Every farther quad it blends pulls the point toward that quad's rotated copy, and where M' bends at a radius under
// d (a 1.5 m path turned in a 4 m room, with props 1-3 m beside it) those copies point every way and their average
// drags walls and props toward the bend's centre, out of the view. So beyond M the map is the nearest quad's rigid
// extension, blended with its neighbours across seams a fifth of a quad wide (docs/method.md "The map beyond M");
// the price is stretch across a seam where two nearest quads are folded apart, instead of a collapse everywhere.
// Exactness: for a rigid M' every E_f is that motion (patch' is the motion, Rot_f its rotation), so the blend is too.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "foldvr/runtime/bezier_map.h"
#include "foldvr/runtime/errors.h"
#include "foldvr/runtime/quad_mesh.h"

namespace foldvr {
namespace {

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// Region margin in quad sizes: wide enough that the quads around an inner corner (one quad away) blend, narrow
// enough that a corridor a few quads away along M is not pulled in.
constexpr double kMarginInQuadSizes = 1.5;
// Width of the band of distances over which quads beyond the nearest one fade in, in quad sizes (see the top).
constexpr double kBlendBandInQuadSizes = 0.2;
// Margin growth with the distance from M. A point on the bisector of an inner corner of M, at distance a from both
// arms, is a / sin(theta / 2) from the corner's quads, theta the angle of the gap outside M (90 degrees for an
// L-shaped floor). 0.5 > 1 / sin(45 deg) - 1 = 0.414 keeps both arms of right-angle (and wider, down to 84 degrees)
// corners one region at any distance; narrower gaps (slits, thin walls) part at their bisector.
constexpr double kMarginPerDistance = 0.5;
// Central-difference step of the outside Jacobian, in quad sizes: truncation ~ step^2, rounding ~ 1e-16 / step.
constexpr double kJacobianStepInQuadSizes = 1e-6;

glm::dvec2 closestOnSegment(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    const glm::dvec2 ab = b - a;
    const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return a + t * ab;
}

// Best rotation + translation taking `from` to `to` (2D Procrustes without reflection).
RigidFrame fitRigid(const std::array<glm::dvec2, 4>& from, const std::array<glm::dvec2, 4>& to) {
    glm::dvec2 cf(0.0), ct(0.0);
    for (int k = 0; k < 4; ++k) {
        cf += from[size_t(k)] * 0.25;
        ct += to[size_t(k)] * 0.25;
    }
    double sumCross = 0.0, sumDot = 0.0;
    for (int k = 0; k < 4; ++k) {
        const glm::dvec2 a = from[size_t(k)] - cf, b = to[size_t(k)] - ct;
        sumCross += cross(a, b);
        sumDot += glm::dot(a, b);
    }
    RigidFrame frame;
    const double norm = std::hypot(sumCross, sumDot);
    if (norm > 0.0) {  // exact 1 and 0 for the identity (sumCross = 0), so M' = M maps to itself bit for bit
        frame.cosAngle = sumDot / norm;
        frame.sinAngle = sumCross / norm;
    }
    frame.translation = ct - frame.rotate(cf);
    return frame;
}

}  // namespace

BezierMap::BezierMap(const QuadMesh& mesh, std::vector<glm::dvec2> foldedVertices, std::vector<glm::dvec2> foldedMidpoints) {
    const std::vector<InteriorEdge>& edges = mesh.interiorEdges();
    FOLDVR_CHECK(foldedVertices.size() == mesh.vertexCount(), "one folded position per navigation-mesh vertex");
    FOLDVR_CHECK(foldedMidpoints.size() == edges.size(), "one folded midpoint (mass) per interior edge");
    const size_t faceCount = mesh.quadCount();
    quads_.resize(faceCount);
    // Folded midpoints per (quad, local edge k = corner k -> k+1); boundary edges stay NaN until averaged below.
    std::vector<std::array<glm::dvec2, 4>> midpoints(faceCount);
    const std::vector<std::array<int, 4>> edgeOfSide = interiorEdgeOfQuadSides(mesh);
    for (size_t f = 0; f < faceCount; ++f)
        for (int k = 0; k < 4; ++k) {
            const int e = edgeOfSide[f][size_t(k)];
            midpoints[f][size_t(k)] = e >= 0 ? foldedMidpoints[size_t(e)] : glm::dvec2(std::numeric_limits<double>::quiet_NaN());
        }
    std::vector<double> sizes(faceCount);
    for (size_t f = 0; f < faceCount; ++f) {
        Quad& quad = quads_[f];
        const std::array<int, 4>& vs = mesh.quad(int(f));
        std::array<glm::dvec2, 4> folded;
        double area2 = 0.0;
        quad.lo = glm::dvec2(std::numeric_limits<double>::infinity());
        quad.hi = -quad.lo;
        for (int k = 0; k < 4; ++k) {
            quad.corners[size_t(k)] = mesh.vertex(vs[size_t(k)]);
            folded[size_t(k)] = foldedVertices[size_t(vs[size_t(k)])];
            quad.lo = glm::min(quad.lo, quad.corners[size_t(k)]);
            quad.hi = glm::max(quad.hi, quad.corners[size_t(k)]);
        }
        for (int k = 0; k < 4; ++k) area2 += cross(quad.corners[size_t(k)], quad.corners[size_t((k + 1) % 4)]);
        quad.orientation = area2 > 0 ? 1.0 : -1.0;
        sizes[f] = std::sqrt(0.5 * std::abs(area2));
        std::array<glm::dvec2, 4>& m = midpoints[f];
        for (int k = 0; k < 4; ++k)
            if (std::isnan(m[size_t(k)].x)) m[size_t(k)] = (folded[size_t(k)] + folded[size_t((k + 1) % 4)]) * 0.5;
        quad.netM = bezier::bilinearNet(quad.corners);
        quad.netFolded = bezier::foldedNet(folded, m);
        quad.frame = fitRigid(quad.corners, folded);
        quad.neighbours = mesh.neighbours(int(f));
    }
    // The median quad size (sqrt of area) is the length unit: a single per-mesh value keeps the region rule the
    // same on both sides of any line (a per-quad size would jump where the nearest quad changes).
    std::vector<double> sorted = sizes;
    std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
    const double quadSize = sorted[sorted.size() / 2];
    margin_ = kMarginInQuadSizes * quadSize;
    blendBand_ = kBlendBandInQuadSizes * quadSize;

    const glm::dvec2 lo = mesh.lo(), hi = mesh.hi();
    gridOrigin_ = lo;
    cellSize_ = quadSize;
    // At most ~4 cells per quad (elongated meshes): beyond that, larger cells.
    const double maxCells = 4.0 * double(faceCount) + 16.0;
    while (std::ceil((hi.x - lo.x) / cellSize_ + 1) * std::ceil((hi.y - lo.y) / cellSize_ + 1) > maxCells) cellSize_ *= 2;
    columns_ = int(std::floor((hi.x - lo.x) / cellSize_)) + 1;
    rows_ = int(std::floor((hi.y - lo.y) / cellSize_)) + 1;
    cells_.assign(size_t(columns_) * size_t(rows_), {});
    for (size_t f = 0; f < faceCount; ++f) {
        const int c0 = std::clamp(int(std::floor((quads_[f].lo.x - lo.x) / cellSize_)), 0, columns_ - 1);
        const int c1 = std::clamp(int(std::floor((quads_[f].hi.x - lo.x) / cellSize_)), 0, columns_ - 1);
        const int r0 = std::clamp(int(std::floor((quads_[f].lo.y - lo.y) / cellSize_)), 0, rows_ - 1);
        const int r1 = std::clamp(int(std::floor((quads_[f].hi.y - lo.y) / cellSize_)), 0, rows_ - 1);
        for (int r = r0; r <= r1; ++r)
            for (int c = c0; c <= c1; ++c) cells_[size_t(r) * size_t(columns_) + size_t(c)].push_back(int(f));
    }
}

bool BezierMap::contains(int f, glm::dvec2 p) const {
    const Quad& q = quads_[size_t(f)];
    for (int k = 0; k < 4; ++k)
        if (q.orientation * cross(q.corners[size_t((k + 1) % 4)] - q.corners[size_t(k)], p - q.corners[size_t(k)]) < 0) return false;
    return true;
}

double BezierMap::distance(int f, glm::dvec2 p, glm::dvec2* closest) const {
    if (contains(f, p)) {
        if (closest) *closest = p;
        return 0.0;
    }
    const Quad& q = quads_[size_t(f)];
    // Squared lengths compared, one square root: this runs for every quad a map search passes (most of the
    // redirected scene's and delta_g's time).
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k) {
        const glm::dvec2 c = closestOnSegment(q.corners[size_t(k)], q.corners[size_t((k + 1) % 4)], p);
        const double d2 = glm::dot(p - c, p - c);
        if (d2 < best) {
            best = d2;
            if (closest) *closest = c;
        }
    }
    return std::sqrt(best);
}

template <class Visit> size_t BezierMap::forEachQuadNear(glm::dvec2 p, double radius, Visit visit) const {
    // The quads of the grid cells the box around p meets (every quad where it meets more cells than there are
    // quads), unsorted: sorting them for every nearestQuad was a fifth of evaluate's time. A per-thread stamp drops
    // a quad met in several cells.
    thread_local std::vector<std::uint64_t> seen;
    thread_local std::uint64_t now = 0;
    if (seen.size() < quads_.size()) seen.assign(quads_.size(), 0);
    ++now;
    size_t visited = 0;
    const auto cell = [&](double x, double origin, int count) {
        const double c = std::floor((x - origin) / cellSize_);
        return c < 0 ? 0 : c > double(count - 1) ? count - 1 : int(c);
    };
    const int c0 = cell(p.x - radius, gridOrigin_.x, columns_), c1 = cell(p.x + radius, gridOrigin_.x, columns_);
    const int r0 = cell(p.y - radius, gridOrigin_.y, rows_), r1 = cell(p.y + radius, gridOrigin_.y, rows_);
    if (double(c1 - c0 + 1) * double(r1 - r0 + 1) > double(quads_.size())) {
        for (size_t f = 0; f < quads_.size(); ++f) visit(int(f));
        return quads_.size();
    }
    for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c)
            for (const int f : cells_[size_t(r) * size_t(columns_) + size_t(c)]) {
                if (seen[size_t(f)] == now) continue;
                seen[size_t(f)] = now;
                ++visited;
                visit(f);
            }
    return visited;
}

std::vector<int> BezierMap::quadsNear(glm::dvec2 p, double radius) const {
    std::vector<int> out;
    forEachQuadNear(p, radius, [&](int f) { out.push_back(f); });
    std::sort(out.begin(), out.end());
    return out;
}

int BezierMap::containingQuad(glm::dvec2 p) const {
    int lowest = -1;  // the lowest index on shared edges, like NavMesh::locate
    forEachQuadNear(p, 0.0, [&](int f) {
        if ((lowest < 0 || f < lowest) && contains(f, p)) lowest = f;
    });
    return lowest;
}

int BezierMap::descendToward(int from, glm::dvec2 p) const {
    FOLDVR_CHECK(from >= 0 && size_t(from) < quads_.size(), "quad out of range");
    int at = from;
    double d = distance(at, p);
    for (;;) {
        int next = at;
        double best = d;
        for (const int n : quads_[size_t(at)].neighbours) {
            const double dn = distance(n, p);
            if (dn < best || (dn == best && n < next)) next = n, best = dn;
        }
        if (next == at) return at;
        at = next, d = best;
    }
}

std::vector<BezierMap::NearbyHome> BezierMap::nearbyHomes(glm::dvec2 p, double radius, size_t limit) const {
    std::vector<int> near = quadsNear(p, radius);  // ascending
    std::vector<double> distanceOf(near.size());
    for (size_t i = 0; i < near.size(); ++i) distanceOf[i] = distance(near[i], p);
    const auto distanceTo = [&](int quad) {
        const auto it = std::lower_bound(near.begin(), near.end(), quad);
        return it != near.end() && *it == quad ? distanceOf[size_t(it - near.begin())] : distance(quad, p);
    };
    std::vector<NearbyHome> out;
    for (size_t i = 0; i < near.size(); ++i) {
        const double d = distanceOf[i];
        if (d > radius) continue;
        bool minimum = true;
        for (const int n : quads_[size_t(near[i])].neighbours) {
            const double dn = distanceTo(n);
            if (dn < d || (dn == d && n < near[i])) {
                minimum = false;
                break;
            }
        }
        if (minimum) out.push_back({near[i], d});
    }
    std::sort(out.begin(), out.end(), [](const NearbyHome& a, const NearbyHome& b) {
        return a.distance < b.distance || (a.distance == b.distance && a.quad < b.quad);
    });
    if (out.size() > limit) out.resize(limit);
    return out;
}

int BezierMap::nearestQuad(glm::dvec2 p) const {
    // Grow a search box until it holds a quad no farther than the box's half width (then no quad outside it is
    // nearer); start at the distance to the mesh's bounding box so far points need few rounds.
    const glm::dvec2 hi = gridOrigin_ + cellSize_ * glm::dvec2(columns_, rows_);
    const double toBox = glm::length(glm::max(glm::dvec2(0.0), glm::max(gridOrigin_ - p, p - hi)));
    for (double radius = toBox + cellSize_;; radius *= 2) {
        int best = -1;
        double bestDistance = std::numeric_limits<double>::infinity();
        const size_t candidates = forEachQuadNear(p, radius, [&](int f) {
            const double d = distance(f, p);
            if (d < bestDistance || (d == bestDistance && f < best)) best = f, bestDistance = d;  // lowest index on ties
        });
        if (best >= 0 && (bestDistance <= radius || candidates == quads_.size())) return best;
    }
}

double BezierMap::marginAt(double nearestDistance) const {
    return std::max(margin_, kMarginPerDistance * nearestDistance);
}

std::vector<BezierMap::Member> BezierMap::reach(int from, glm::dvec2 p, double limit, const std::vector<int>& settle) const {
    // Minimax Dijkstra: a quad's path value is the largest distance met on the best path to it. It is continuous in
    // p (a min of maxes of continuous distances), which is what lets weights fade where regions join or part.
    // The best entry so far per quad lives in a per-thread array indexed by quad, valid where its stamp is this
    // call's: every scene vertex runs this once or twice, and a hash map's allocations were half of its time.
    struct Scratch {
        std::vector<Member> best;
        std::vector<std::uint64_t> stamp;
        std::uint64_t now = 0;
        std::vector<Member> open;
        std::vector<std::uint64_t> wanted;  // == now: a quad of `settle` not found yet
    };
    thread_local Scratch scratch;
    if (scratch.best.size() < quads_.size()) {
        scratch.best.resize(quads_.size());
        scratch.stamp.assign(quads_.size(), 0);
        scratch.wanted.assign(quads_.size(), 0);
    }
    const std::uint64_t now = ++scratch.now;  // a new map on this thread starts at a fresh stamp too
    const auto later = [](const Member& a, const Member& b) { return a.path > b.path || (a.path == b.path && a.quad > b.quad); };
    const double d0 = distance(from, p);
    std::vector<Member>& open = scratch.open;  // the heap, its storage kept between calls
    open.assign(1, Member{from, d0, d0});
    std::vector<Member> done;
    size_t wanted = 0;
    for (const int q : settle)
        if (scratch.wanted[size_t(q)] != now) scratch.wanted[size_t(q)] = now, ++wanted;
    scratch.best[size_t(from)] = open[0];
    scratch.stamp[size_t(from)] = now;
    while (!open.empty()) {
        std::pop_heap(open.begin(), open.end(), later);
        const Member m = open.back();
        open.pop_back();
        if (m.path > scratch.best[size_t(m.quad)].path) continue;  // stale: a better path was queued later
        done.push_back(m);
        if (wanted > 0 && scratch.wanted[size_t(m.quad)] == now) {
            scratch.wanted[size_t(m.quad)] = 0;  // found once: a stale entry is skipped before
            if (--wanted == 0) break;
        }
        for (int n : quads_[size_t(m.quad)].neighbours) {
            Member& entry = scratch.best[size_t(n)];
            if (scratch.stamp[size_t(n)] != now) {
                scratch.stamp[size_t(n)] = now;
                entry = Member{n, distance(n, p), std::numeric_limits<double>::infinity()};
            }
            const double path = std::max(m.path, entry.distance);
            if (!(path < limit) || path >= entry.path) continue;
            entry.path = path;
            open.push_back(entry);
            std::push_heap(open.begin(), open.end(), later);
        }
    }
    return done;
}

std::vector<BezierMap::Member> BezierMap::region(int nearest, glm::dvec2 p) const {
    const double d = distance(nearest, p);
    return reach(nearest, p, d + 2.0 * marginAt(d));
}

// The settle radius is a hair wider than the distance weight's band, so that no quad whose weight rounds above 0
// is left out: the blend is the full region's, bit for bit.
constexpr double kSettleSlack = 1e-9;

std::vector<int> BezierMap::quadsWithin(glm::dvec2 p, double radius) const {
    std::vector<int> out;
    forEachQuadNear(p, radius, [&](int f) {
        if (distance(f, p) < radius) out.push_back(f);
    });
    return out;
}

std::vector<BezierMap::Member> BezierMap::blendRegion(int nearest, glm::dvec2 p) const {
    const double d = distance(nearest, p), band = std::min(d, blendBand_);
    return reach(nearest, p, d + 2.0 * marginAt(d), quadsWithin(p, d + band * (1.0 + kSettleSlack) + kSettleSlack));
}

glm::dvec2 BezierMap::bezierIn(int f, glm::dvec2 p) const {
    const Quad& q = quads_[size_t(f)];
    return bezier::evaluate(q.netFolded, bezier::invertBilinear(q.corners, p));
}

std::vector<BezierMap::Blend::Term> BezierMap::blendTerms(int nearest, const std::vector<Member>& region, glm::dvec2 p) const {
    const double d = distance(nearest, p), margin = marginAt(d), band = std::min(d, blendBand_);
    const auto fall = [](double x) {  // 1 at x <= 0, 0 at x >= 1, C1 (zero slope at both ends)
        x = std::clamp(x, 0.0, 1.0);
        return 1.0 - x * x * (3.0 - 2.0 * x);
    };
    std::vector<Blend::Term> terms;
    for (const Member& m : region) {
        // Distance weight over [d, d + band]: collapses onto the quads touching the closest point at M's boundary.
        // Path gate over [d + margin, d + 2 margin]: quads joined only through far quads fade out continuously.
        const double weight = fall((m.distance - d) / band) * fall((m.path - d - margin) / margin);
        if (weight <= 0.0) continue;
        glm::dvec2 c;
        distance(m.quad, p, &c);
        terms.push_back({m.quad, weight, c});
    }
    return terms;
}

glm::dvec2 BezierMap::weightedMean(const std::vector<Blend::Term>& terms, glm::dvec2 p) const {
    glm::dvec2 sum(0.0);
    double weightSum = 0.0;
    for (const Blend::Term& t : terms) {
        sum += t.weight * (bezierIn(t.quad, t.closest) + quads_[size_t(t.quad)].frame.rotate(p - t.closest));
        weightSum += t.weight;
    }
    return sum / weightSum;  // the nearest quad has weight 1
}

glm::dvec2 BezierMap::extend(int nearest, const std::vector<Member>& region, glm::dvec2 p) const {
    return weightedMean(blendTerms(nearest, region, p), p);
}

BezierMap::Blend BezierMap::blendFrom(int homeQuad, glm::dvec2 p) const {
    Blend blend;
    blend.nearest = mapFromQuad(homeQuad, p);
    if (distance(blend.nearest, p) != 0.0) blend.terms = blendTerms(blend.nearest, blendRegion(blend.nearest, p), p);
    return blend;
}

glm::dvec2 BezierMap::mapBlended(const Blend& blend, glm::dvec2 p) const {
    FOLDVR_CHECK(blend.nearest >= 0 && size_t(blend.nearest) < quads_.size(), "blend of another mesh");
    return blend.terms.empty() ? bezierIn(blend.nearest, p) : weightedMean(blend.terms, p);
}

glm::dvec2 BezierMap::map(glm::dvec2 p) const {
    const int inside = containingQuad(p);
    if (inside >= 0) return bezierIn(inside, p);
    const int nearest = nearestQuad(p);
    return extend(nearest, blendRegion(nearest, p), p);
}

int BezierMap::mapFromQuad(int homeQuad, glm::dvec2 p) const {
    FOLDVR_CHECK(homeQuad >= 0 && size_t(homeQuad) < quads_.size(), "home quad out of range");
    // The home's region is that of the nearest quad joined to it through quads closer than its own margin.
    const double dHome = distance(homeQuad, p);
    int nearest = homeQuad;
    double dNearest = dHome;
    // Inside the home quad none is nearer, and the quads as near (p on their shared boundary) all touch p: the
    // search needs to pass only those.
    const double limit = dHome == 0.0 ? std::numeric_limits<double>::min() : dHome + marginAt(dHome);
    // Only a quad no farther than the home can be nearer: the search may stop once it has found all of those.
    const std::vector<int> rivals = quadsWithin(p, dHome * (1.0 + kSettleSlack) + kSettleSlack);
    for (const Member& m : reach(homeQuad, p, limit, rivals))
        if (m.distance < dNearest || (m.distance == dNearest && m.quad < nearest)) nearest = m.quad, dNearest = m.distance;
    return nearest;
}

glm::dvec2 BezierMap::mapFrom(int homeQuad, glm::dvec2 p) const { return mapAtNearest(mapFromQuad(homeQuad, p), p); }

glm::dvec2 BezierMap::mapAtNearest(int nearest, glm::dvec2 p) const {
    FOLDVR_CHECK(nearest >= 0 && size_t(nearest) < quads_.size(), "quad out of range");
    if (distance(nearest, p) == 0.0) return bezierIn(nearest, p);  // on M within the region
    return extend(nearest, blendRegion(nearest, p), p);
}

bool BezierMap::regionHas(int nearestQuad, glm::dvec2 p, int quad) const {
    const double d = distance(nearestQuad, p);
    const std::vector<Member> found = reach(nearestQuad, p, d + 2.0 * marginAt(d), {quad});
    return !found.empty() && found.back().quad == quad;
}

std::vector<int> BezierMap::homeRegion(glm::dvec2 p) const {
    std::vector<int> out;
    for (const Member& m : region(nearestQuad(p), p)) out.push_back(m.quad);
    std::sort(out.begin(), out.end());
    return out;
}

glm::dmat2 BezierMap::jacobian(glm::dvec2 p) const {
    const int inside = containingQuad(p);
    if (inside >= 0) {
        const Quad& q = quads_[size_t(inside)];
        const glm::dvec2 st = bezier::invertBilinear(q.corners, p);
        // dp'/dp = dp'/d(s,t) * (dp/d(s,t))^-1; the M net's patch is the bilinear map.
        return bezier::derivatives(q.netFolded, st) * glm::inverse(bezier::derivatives(q.netM, st));
    }
    const double h = kJacobianStepInQuadSizes * margin_ / kMarginInQuadSizes;
    const glm::dvec2 dx = (map(p + glm::dvec2(h, 0)) - map(p - glm::dvec2(h, 0))) / (2 * h);
    const glm::dvec2 dz = (map(p + glm::dvec2(0, h)) - map(p - glm::dvec2(0, h))) / (2 * h);
    return glm::dmat2(dx, dz);
}

}  // namespace foldvr
