#pragma once
// A navigation mesh generated from the scene's walkable floor (docs/editor.md "Layout", Generate from floor): a grid
// of square quads over the floor plan, each kept where the floor under it is walkable, level with the floor, and has
// head room. Vertical lines through sample points are intersected with the scene's triangles (a CGAL AABB tree); a
// sample is walkable when it meets an upward-facing surface no steeper than maxSlopeDegrees within stepTolerance of
// the floor height, with no other surface within headClearance above it. The result is the largest edge-connected
// piece of walkable cells, a valid NavMesh the designer then edits.
#include <limits>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/runtime/render_parameters.h"  // kDefaultEyeHeight

namespace foldvr {

class Context;
struct Scene;

struct NavMeshGenerationParameters {
    double cellSize = 1.0;          // metres, side of each quad: designers draw 1-2 m quads [0.05, 10]
    double eyeHeight = kDefaultEyeHeight;         // metres; the head room must hold the eyes plus headroom above them [0.1, 3]
    double headClearance = 2.0;     // metres of free space above the floor (at least eyeHeight) [0.1, 10]
    double maxSlopeDegrees = 30.0;  // steepest walkable surface [0, 89]
    double stepTolerance = 0.25;    // metres a walkable surface may sit above or below the floor height [0, 2]
    // Height of the floor; NaN picks the height where most cells can stand under a ceiling (the main indoor level;
    // roofs open to the sky are left out unless nothing is covered).
    double floorHeight = std::numeric_limits<double>::quiet_NaN();
    // Each cell is tested at its centre and at four points this fraction of a half cell towards its corners, so a
    // cell half over a wall or a stair well is left out [0, 0.95].
    double cornerInset = 0.7;
};

struct GeneratedNavMesh {
    RawPolygonMesh mesh;           // quads at the floor height, counter-clockwise seen from +Y
    double floorHeight = 0.0;      // metres (found or given)
    size_t walkableCells = 0;      // before keeping the largest connected piece
    size_t keptCells = 0;
};

// Throws InputError(sourceName, ...) when the parameters are out of range or no walkable floor is found.
// Progress "navmesh" per grid row; cancellation is polled per row.
GeneratedNavMesh generateNavMesh(const Scene& scene, const NavMeshGenerationParameters& parameters,
                                 const std::string& sourceName, Context& context);

// A path network (docs/pipeline.md "Paths, not floors"; docs/method.md "Path networks"): the skeleton of the walkable
// floor, pruned of spurs shorter than the width, widened to the width, as grid quads of parameters.cellSize.
struct PathNetworkParameters {
    double width = 1.5;  // metres across a path: the paper's corridors are 1-2 m wide [0.3, 10]
    // Quads that follow the paths (two across, cellSize long, fans at junctions); false, or where they cannot be
    // built or would leave the walkable floor: grid quads, a staircase where a path runs diagonally.
    bool followPaths = true;
    // The shorter side of the room the network is folded into, metres; 0: unknown, quads as cellSize makes them.
    // Quads longer than pathQuadLengthLimit for it are split in four (as often as needed): the folding bends
    // paths at about the radius the room leaves them, and quads that long would kink the path at their edges.
    double roomShorterSide = 0.0;
};

struct GeneratedPathNetwork {
    GeneratedNavMesh navmesh;     // the quads along the paths; walkableCells / keptCells count path cells
    double floorArea = 0.0;       // m^2 of the walkable floor the skeleton was taken from (quad-sized cells)
    double skeletonLength = 0.0;  // metres of skeleton after pruning
    size_t spursPruned = 0;       // spurs shorter than the width removed
    bool followsPaths = false;    // the quads follow the paths (else grid quads)
    std::string gridReason;       // why grid quads were used although followPaths was asked for
    int splits = 0;               // times every quad was split in four for the room
    double quadLength = 0.0;      // metres, a quad's nominal length along its path after the splits
    double roomShorterSide = 0.0; // the room it was split for (0: none)
};

// For each top-view point, whether a visitor can stand there at `floorHeight` (within parameters.stepTolerance, with
// parameters.headClearance free above), as the generators sample the floor. What the Path tool checks under a path
// drawn by hand (a wall, a crate or a drop under it). Throws InputError for parameters out of range.
std::vector<char> standsOnFloor(const Scene& scene, const std::vector<glm::dvec2>& points, double floorHeight,
                                const NavMeshGenerationParameters& parameters);
// The faces of `mesh` from `firstFace` on that no visitor can use: their centre, or a corner pulled a quarter toward
// it, is not stood on (standsOnFloor), the rule the path-network generator holds its quads to. Ascending.
std::vector<int> facesOffTheFloor(const Scene& scene, const RawPolygonMesh& mesh, size_t firstFace, double floorHeight,
                                  const NavMeshGenerationParameters& parameters);

// The longest quad along a path of `width` that the tightest turn a room of that shorter side leaves the path
// (centre-line radius (side - width) / 2, at least width / 2) spans four of per quarter turn; infinite for side 0.
double pathQuadLengthLimit(double width, double roomShorterSide);
// How often quads `quadLength` long along a path of `width` are split in four (halving their length) until they are
// within pathQuadLengthLimit: what generatePathNetwork and the Path tool do for the room. 0 for side 0.
int pathSplitsForRoom(double quadLength, double width, double roomShorterSide);
// Every quad split into four through its edges' midpoints and its centre (shared edges split once: still
// conforming); corners stay where they are.
RawPolygonMesh quadsSplitInFour(const RawPolygonMesh& mesh);

// What kind of quads a path network has, for the designer: following the paths, or grid quads and why.
std::string describePathQuads(const GeneratedPathNetwork& network);

// The same sampling as generateNavMesh at a third of the quad size, so the skeleton runs through the floor's
// middle to a third of a quad. Throws InputError(sourceName, ...) as generateNavMesh does, and when the quads are
// wider than half the path (a path must be at least two quads across to stay connected through its turns).
GeneratedPathNetwork generatePathNetwork(const Scene& scene, const NavMeshGenerationParameters& parameters,
                                         const PathNetworkParameters& paths, const std::string& sourceName,
                                         Context& context);

}  // namespace foldvr
