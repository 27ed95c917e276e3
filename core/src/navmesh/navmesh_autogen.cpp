// Navigation-mesh generation from the walkable floor (navmesh_autogen.h).
#include "foldvr/core/navmesh/navmesh_autogen.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <glm/common.hpp>

#include "foldvr/core/project/context.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/errors.h"
#include "navmesh_grid.h"

namespace foldvr {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Triangle3 = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

constexpr double kVerticalNormal = 1e-6;  // |n.y| below this: a vertical triangle, which a vertical line never crosses

struct Surface {
    double height;
    double normalY;  // of the front side's unit normal: > 0 faces up
    bool walkable;   // faces up and is not steeper than the slope limit
};

// The scene's triangles as an AABB tree, and the surfaces a vertical line meets there, from low to high.
class VerticalProbe {
public:
    VerticalProbe(const Scene& scene, double maxSlopeDegrees) : minNormalY_(std::cos(maxSlopeDegrees * M_PI / 180.0)) {
        triangles_.reserve(scene.indices.size() / 3);
        for (size_t i = 0; i + 2 < scene.indices.size(); i += 3) {
            const auto p = [&](size_t k) {
                const glm::vec3 v = scene.vertices[scene.indices[i + k]].position;
                return Kernel::Point_3(v.x, v.y, v.z);
            };
            const Triangle3 t(p(0), p(1), p(2));
            if (!t.is_degenerate()) triangles_.push_back(t);
        }
        const Bounds3 b = scene.statistics().bounds;
        lowY_ = double(b.lo.y) - 1.0;
        highY_ = double(b.hi.y) + 1.0;
        tree_.insert(triangles_.begin(), triangles_.end());
        tree_.build();
    }

    bool empty() const { return triangles_.empty(); }

    std::vector<Surface> surfacesAt(double x, double z) const {
        const Kernel::Segment_3 line(Kernel::Point_3(x, highY_, z), Kernel::Point_3(x, lowY_, z));
        std::vector<Tree::Primitive_id> hits;
        tree_.all_intersected_primitives(line, std::back_inserter(hits));
        std::vector<Surface> out;
        for (const TriangleIterator& t : hits) {
            const Kernel::Vector_3 n = CGAL::cross_product(t->vertex(1) - t->vertex(0), t->vertex(2) - t->vertex(0));
            const double length = std::sqrt(n.squared_length());
            if (std::abs(n.y()) < kVerticalNormal * length) continue;
            // The plane's height over (x, z): n . (p - v0) = 0 solved for y.
            const Kernel::Point_3& v0 = t->vertex(0);
            const double y = v0.y() - (n.x() * (x - v0.x()) + n.z() * (z - v0.z())) / n.y();
            // One stands on the front (glTF: counter-clockwise) side: the underside of a crate or of a wall box is
            // horizontal too, but faces down into solid matter.
            out.push_back({y, n.y() / length, n.y() >= minNormalY_ * length});
        }
        std::sort(out.begin(), out.end(), [](const Surface& a, const Surface& b) { return a.height < b.height; });
        return out;
    }

private:
    std::vector<Triangle3> triangles_;
    Tree tree_;
    double minNormalY_, lowY_ = 0.0, highY_ = 0.0;
};

// The places one can stand in this column: walkable surfaces with the head room free above them; `covered` when
// another surface lies somewhere above (a ceiling: indoors, not a roof top).
struct Standing {
    double height;
    bool covered;
};
std::vector<Standing> standingHeights(const std::vector<Surface>& surfaces, double clearance) {
    constexpr double kCoplanar = 1e-3;  // metres: surfaces this close count as one level
    std::vector<Standing> out;
    for (size_t i = 0; i < surfaces.size(); ++i) {
        if (!surfaces[i].walkable) continue;
        const double h = surfaces[i].height;
        // Something standing on this level (a crate's or a wall's underside, facing down at the same height).
        bool occupied = false;
        size_t j = 0;
        for (; j < surfaces.size() && surfaces[j].height < h + kCoplanar; ++j)
            occupied |= j != i && surfaces[j].height > h - kCoplanar && surfaces[j].normalY < 0;
        if (occupied) continue;
        if (j == surfaces.size()) {
            out.push_back({h, false});  // open to the sky
            continue;
        }
        // The next surface above must face down (a ceiling): facing up, it is the top of a solid we are inside.
        if (surfaces[j].normalY < 0 && surfaces[j].height - h >= clearance) out.push_back({h, true});
    }
    return out;
}

void checkParameters(const NavMeshGenerationParameters& p, const std::string& source) {
    const auto range = [&](double v, double lo, double hi, const char* name) {
        if (!(v >= lo && v <= hi)) {
            std::ostringstream m;
            m << name << " " << v << " is outside [" << lo << ", " << hi << "]";
            throw InputError(source, m.str());
        }
    };
    range(p.cellSize, 0.05, 10, "cell size");
    range(p.eyeHeight, 0.1, 3, "eye height");
    range(p.headClearance, 0.1, 10, "head clearance");
    range(p.maxSlopeDegrees, 0, 89, "max slope");
    range(p.stepTolerance, 0, 2, "step tolerance");
    range(p.cornerInset, 0, 0.95, "corner inset");
    if (p.headClearance < p.eyeHeight) throw InputError(source, "the head clearance is lower than the eye height");
}

}  // namespace

std::vector<int> facesOffTheFloor(const Scene& scene, const RawPolygonMesh& mesh, size_t firstFace, double floorHeight,
                                  const NavMeshGenerationParameters& parameters) {
    std::vector<glm::dvec2> points;
    std::vector<size_t> firstPoint;
    for (size_t f = firstFace; f < mesh.faces.size(); ++f) {
        firstPoint.push_back(points.size());
        const std::vector<glm::dvec2> probe = navmesh_grid::floorProbePoints(mesh, f);
        points.insert(points.end(), probe.begin(), probe.end());
    }
    firstPoint.push_back(points.size());
    const std::vector<char> stands = standsOnFloor(scene, points, floorHeight, parameters);
    std::vector<int> off;
    for (size_t i = 0; i + 1 < firstPoint.size(); ++i)
        if (!std::all_of(stands.begin() + long(firstPoint[i]), stands.begin() + long(firstPoint[i + 1]), [](char c) { return c != 0; }))
            off.push_back(int(firstFace + i));
    return off;
}

std::vector<char> standsOnFloor(const Scene& scene, const std::vector<glm::dvec2>& points, double floorHeight,
                                const NavMeshGenerationParameters& parameters) {
    checkParameters(parameters, "");
    const VerticalProbe probe(scene, parameters.maxSlopeDegrees);
    std::vector<char> out(points.size(), 0);
    if (probe.empty()) return out;
    for (size_t i = 0; i < points.size(); ++i) {
        const std::vector<Standing> heights = standingHeights(probe.surfacesAt(points[i].x, points[i].y), parameters.headClearance);
        out[i] = std::any_of(heights.begin(), heights.end(),
                             [&](const Standing& h) { return std::abs(h.height - floorHeight) <= parameters.stepTolerance; });
    }
    return out;
}

namespace navmesh_grid {

std::vector<glm::dvec2> floorProbePoints(const RawPolygonMesh& mesh, size_t face) {
    const auto top = [&](int v) { return glm::dvec2(mesh.vertices[size_t(v)].x, mesh.vertices[size_t(v)].z); };
    glm::dvec2 centre(0.0);
    for (const int v : mesh.faces[face]) centre += top(v);
    centre /= double(mesh.faces[face].size());
    std::vector<glm::dvec2> points{centre};
    for (const int v : mesh.faces[face]) points.push_back(glm::mix(top(v), centre, 0.25));
    return points;
}

WalkableGrid sampleWalkableGrid(const Scene& scene, const NavMeshGenerationParameters& parameters,
                                const std::string& sourceName, Context& context) {
    checkParameters(parameters, sourceName);
    const VerticalProbe probe(scene, parameters.maxSlopeDegrees);
    if (probe.empty()) throw InputError(sourceName, "the scene has no triangles to stand on");
    const Bounds3 b = scene.statistics().bounds;
    const double cell = parameters.cellSize;
    WalkableGrid grid;
    grid.cell = cell;
    grid.columns = std::max(1, int(std::ceil((double(b.hi.x) - double(b.lo.x)) / cell)));
    grid.rows = std::max(1, int(std::ceil((double(b.hi.z) - double(b.lo.z)) / cell)));
    const int columns = grid.columns, rows = grid.rows;
    constexpr long kMaxCells = 4'000'000;  // 2,000 x 2,000 cells; beyond that the cell size is wrong for the scene
    if (long(columns) * long(rows) > kMaxCells)
        throw InputError(sourceName, "a " + std::to_string(cell) + " m grid over this scene has more than 4 million cells: use a larger cell size");
    const glm::dvec2 origin(b.lo.x, b.lo.z);
    grid.origin = origin;
    // Standing heights at every cell's five samples (centre first).
    const double inset = 0.5 * cell * parameters.cornerInset;
    const std::array<glm::dvec2, 5> offsets{glm::dvec2(0, 0), {-inset, -inset}, {-inset, inset}, {inset, inset}, {inset, -inset}};
    std::vector<std::array<std::vector<Standing>, 5>> samples(size_t(columns) * size_t(rows));
    context.progress("navmesh", 0, size_t(rows));
    for (int r = 0; r < rows; ++r) {
        context.throwIfCancelled();
        for (int c = 0; c < columns; ++c) {
            const glm::dvec2 centre = origin + glm::dvec2((c + 0.5) * cell, (r + 0.5) * cell);
            for (size_t s = 0; s < offsets.size(); ++s) {
                const glm::dvec2 p = centre + offsets[s];
                samples[size_t(r) * size_t(columns) + size_t(c)][s] =
                    standingHeights(probe.surfacesAt(p.x, p.y), parameters.headClearance);
            }
        }
        context.progress("navmesh", size_t(r + 1), size_t(rows));
    }

    WalkableGrid& out = grid;
    out.floorHeight = parameters.floorHeight;
    if (std::isnan(out.floorHeight)) {
        // The main indoor level: the 5 cm band where most cell centres can stand under a ceiling (roofs are
        // walkable too but open to the sky); all standing places when nothing is covered (an open scene).
        std::map<long, size_t> votes;
        const bool anyCovered = std::any_of(samples.begin(), samples.end(), [](const auto& s) {
            return std::any_of(s[0].begin(), s[0].end(), [](const Standing& h) { return h.covered; });
        });
        const auto counts = [&](const Standing& h) { return h.covered || !anyCovered; };
        for (const auto& s : samples)
            for (const Standing& h : s[0])
                if (counts(h)) ++votes[std::lround(h.height / 0.05)];
        if (votes.empty()) throw InputError(sourceName, "no walkable floor with " + std::to_string(parameters.headClearance) + " m of head room found");
        const auto best = std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
        // The mean of the heights in the winning band, so a floor at y = -7.5 comes out as -7.5, not a band edge.
        double sum = 0.0;
        size_t n = 0;
        for (const auto& s : samples)
            for (const Standing& h : s[0])
                if (counts(h) && std::lround(h.height / 0.05) == best->first) sum += h.height, ++n;
        out.floorHeight = sum / double(n);
    }
    std::vector<char>& walkable = out.walkable;
    walkable.assign(samples.size(), 0);
    for (size_t i = 0; i < samples.size(); ++i)
        walkable[i] = std::all_of(samples[i].begin(), samples[i].end(), [&](const std::vector<Standing>& heights) {
            return std::any_of(heights.begin(), heights.end(), [&](const Standing& h) {
                return std::abs(h.height - out.floorHeight) <= parameters.stepTolerance;
            });
        });
    out.walkableCells = size_t(std::count(walkable.begin(), walkable.end(), 1));
    if (out.walkableCells == 0) throw InputError(sourceName, "no walkable cell at the floor height");
    return grid;
}


std::vector<char> largestEdgeConnectedPiece(const std::vector<char>& cells, int columns, int rows, size_t& keptCells) {
    // Flood fill in row-major order, so ties go to the piece met first.
    std::vector<int> piece(cells.size(), -1);
    std::vector<size_t> pieceSize;
    for (size_t start = 0; start < cells.size(); ++start) {
        if (!cells[start] || piece[start] >= 0) continue;
        const int id = int(pieceSize.size());
        pieceSize.push_back(0);
        std::vector<size_t> stack{start};
        piece[start] = id;
        while (!stack.empty()) {
            const size_t i = stack.back();
            stack.pop_back();
            ++pieceSize.back();
            const int c = int(i % size_t(columns)), r = int(i / size_t(columns));
            for (const auto& [dc, dr] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                const int nc = c + dc, nr = r + dr;
                if (nc < 0 || nr < 0 || nc >= columns || nr >= rows) continue;
                const size_t j = size_t(nr) * size_t(columns) + size_t(nc);
                if (cells[j] && piece[j] < 0) piece[j] = id, stack.push_back(j);
            }
        }
    }
    std::vector<char> kept(cells.size(), 0);
    keptCells = 0;
    if (pieceSize.empty()) return kept;
    const int best = int(std::max_element(pieceSize.begin(), pieceSize.end()) - pieceSize.begin());
    keptCells = pieceSize[size_t(best)];
    for (size_t i = 0; i < cells.size(); ++i) kept[i] = piece[i] == best;
    return kept;
}

RawPolygonMesh quadsOfCells(const std::vector<char>& cells, const WalkableGrid& grid) {
    // Vertices shared at the grid nodes, (x0,z0) -> (x0,z1) -> (x1,z1) -> (x1,z0): counter-clockwise seen from +Y.
    RawPolygonMesh mesh;
    std::map<std::pair<int, int>, int> nodes;
    const auto node = [&](int c, int r) {
        const auto [it, inserted] = nodes.try_emplace({c, r}, int(mesh.vertices.size()));
        if (inserted) mesh.vertices.push_back({grid.origin.x + c * grid.cell, grid.floorHeight, grid.origin.y + r * grid.cell});
        return it->second;
    };
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.columns; ++c)
            if (cells[size_t(r) * size_t(grid.columns) + size_t(c)])
                mesh.faces.push_back({node(c, r), node(c, r + 1), node(c + 1, r + 1), node(c + 1, r)});
    return mesh;
}

}  // namespace navmesh_grid

GeneratedNavMesh generateNavMesh(const Scene& scene, const NavMeshGenerationParameters& parameters,
                                 const std::string& sourceName, Context& context) {
    using namespace navmesh_grid;
    const WalkableGrid grid = sampleWalkableGrid(scene, parameters, sourceName, context);
    GeneratedNavMesh out;
    out.floorHeight = grid.floorHeight;
    out.walkableCells = grid.walkableCells;
    // The largest edge-connected piece: a navigation mesh is one piece.
    const std::vector<char> kept = largestEdgeConnectedPiece(grid.walkable, grid.columns, grid.rows, out.keptCells);
    out.mesh = quadsOfCells(kept, grid);
    return out;
}

}  // namespace foldvr
