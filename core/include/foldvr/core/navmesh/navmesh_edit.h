#pragma once
// Editing the navigation mesh M (the editor's authoring tools, docs/editor.md "Navigation-mesh tools (top view)"):
// an editable document over a RawPolygonMesh, edit commands and an undo/redo history. Headless, so every edit is testable without a window.
//
// Undo is snapshot based: before a command runs, the history keeps a copy of the whole mesh, and undo puts that copy
// back. A copy is ~100 KB even for the 1690-quad sample, so a few hundred steps cost a few tens of MB, and restoring
// a copy is exact by construction (byte-for-byte the same file after undo), which a hand-written inverse of every
// command (weld, delete with renumbering, strip split) would have to prove case by case. Redo re-runs the command
// on the restored copy; commands are deterministic, so it gives the same mesh again.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

// A command that does not apply to the mesh as it is (unknown face, an edge that is not on the boundary, ...).
// The mesh is left unchanged.
class EditError : public Error {
public:
    using Error::Error;
};

// One edit. apply() changes `mesh` or throws EditError and leaves it as it was. Top-view points are (x, z); new
// vertices are placed at `floorHeight`. New vertices at the position of an existing one (within 1e-6 m) reuse it,
// so quads drawn against the mesh are connected to it.
class EditCommand {
public:
    virtual ~EditCommand() = default;
    virtual std::string name() const = 0;  // for the history ("Add quad", "Extrude edge", ...)
    virtual void apply(RawPolygonMesh& mesh, double floorHeight) const = 0;
};

// A quad from four corners in any rotational order; clockwise input (seen from +Y) is reversed to counter-clockwise.
std::unique_ptr<EditCommand> addQuad(const std::array<glm::dvec2, 4>& corners);
// An axis-aligned rectangle from two opposite corners.
std::unique_ptr<EditCommand> addRectangle(glm::dvec2 corner0, glm::dvec2 corner1);
// A new quad on the outside of the boundary edge v0-v1 (used by exactly one face), swept by `offset`, which must
// point away from that face.
std::unique_ptr<EditCommand> extrudeEdge(int v0, int v1, glm::dvec2 offset);
// Moves the vertices (top view; heights unchanged) by `delta`.
std::unique_ptr<EditCommand> moveVertices(std::vector<int> vertices, glm::dvec2 delta);
// Rotates the vertices about `centre` by `radians`, counter-clockwise seen from +Y (top view; heights unchanged).
std::unique_ptr<EditCommand> rotateVertices(std::vector<int> vertices, glm::dvec2 centre, double radians);
// Scales the vertices about `centre` by `factor` (refused for 0, which would collapse them).
std::unique_ptr<EditCommand> scaleVertices(std::vector<int> vertices, glm::dvec2 centre, double factor);
// Deletes the faces, then the vertices only they used; everything else keeps its order.
std::unique_ptr<EditCommand> deleteFaces(std::vector<int> faces);
// Splits quad `face` in two through the midpoints of its edge `edge` (0..3, from corner edge to edge+1) and of the
// opposite edge. So that no T-junction is left, the cut runs on through the neighbouring quads across those edges
// (the strip of quads, as a loop cut does) until it reaches the boundary or comes back.
std::unique_ptr<EditCommand> splitQuad(int face, int edge);
// Replaces vertex `remove` by `keep` in every face and deletes it. Refused when both are corners of one face.
std::unique_ptr<EditCommand> weldVertices(int keep, int remove);
// A path drawn as a polyline (the Path tool, docs/editor.md "Navigation-mesh tools"): a strip two quads across,
// `width` wide, its quads about `quadLength` long, following the polyline as a generated path network does
// (docs/method.md "Path networks"), then every quad split in four `splits` times (2 << splits across; the Path tool
// splits for the project's room, pathSplitsForRoom). An end within `width` of a straight run of as many boundary
// edges of the mesh, about as wide as the path (the end of a strip, a straight stretch of boundary), starts on
// that run, its vertices the strip's end, leaving the mesh straight out for its first quad: the path joins the mesh
// without a T-junction. Other ends stop at the polyline's end. Refused (EditError, mesh unchanged) for fewer than
// two distinct points, a width outside [0.3, 10], quads longer than half the width, splits outside [0, 4], turns
// the strip cannot follow, or a strip that lies over the mesh's quads.
std::unique_ptr<EditCommand> addPath(std::vector<glm::dvec2> polyline, double width, double quadLength, int splits = 0);
// Replaces the whole mesh by `mesh` (the auto-generated one); `name` for the history.
std::unique_ptr<EditCommand> replaceMesh(RawPolygonMesh mesh, std::string name);

// Snapping of a top-view point: to the nearest existing vertex within vertexRadius first, else to the grid.
struct SnapSettings {
    bool toGrid = true;
    double gridSize = 0.5;       // metres
    bool toVertices = true;
    double vertexRadius = 0.25;  // metres
};
struct SnapResult {
    glm::dvec2 point;
    int vertex = -1;  // the vertex snapped to, or -1
};
// `ignore` lists vertices not to snap to (those being dragged).
SnapResult snapPoint(const RawPolygonMesh& mesh, glm::dvec2 p, const SnapSettings& settings,
                     const std::vector<int>& ignore = {});

// Undo and redo stacks of snapshots (see the top of this file).
class EditHistory {
public:
    explicit EditHistory(size_t maxSteps = 500) : maxSteps_(maxSteps) {}
    // Runs the command on `mesh`; on EditError nothing is recorded and the error propagates.
    void execute(std::unique_ptr<EditCommand> command, RawPolygonMesh& mesh, double floorHeight);
    bool undo(RawPolygonMesh& mesh);                      // false when there is nothing to undo
    bool redo(RawPolygonMesh& mesh, double floorHeight);  // false when there is nothing to redo
    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    std::string undoName() const { return undo_.empty() ? "" : undo_.back().command->name(); }
    std::string redoName() const { return redo_.empty() ? "" : redo_.back().command->name(); }
    size_t undoCount() const { return undo_.size(); }

private:
    struct Step {
        std::unique_ptr<EditCommand> command;
        RawPolygonMesh before;
    };
    size_t maxSteps_;
    std::vector<Step> undo_, redo_;
};

// The navigation mesh being edited: the mesh, its floor height, the history, the live validation report and
// whether it differs from the file. Every change goes through execute / undo / redo.
class NavMeshDocument {
public:
    NavMeshDocument() : NavMeshDocument(RawPolygonMesh{}) {}
    // The floor height is the mean vertex height (0 for an empty mesh) and is kept even if every face goes.
    explicit NavMeshDocument(RawPolygonMesh mesh, std::string path = "");
    static NavMeshDocument load(const std::string& objPath);  // readObj; throws InputError

    const RawPolygonMesh& mesh() const { return mesh_; }
    double floorHeight() const { return floorHeight_; }
    glm::dvec2 vertex(int v) const { return {mesh_.vertices[size_t(v)].x, mesh_.vertices[size_t(v)].z}; }
    const std::string& path() const { return path_; }

    // Throw EditError (mesh unchanged) when the command does not apply.
    void execute(std::unique_ptr<EditCommand> command);
    bool undo();
    bool redo();
    const EditHistory& history() const { return history_; }

    // validateNavMesh on the current mesh, recomputed after every change.
    const NavMeshReport& report() const { return report_; }
    // Changes since load or the last save (undoing back to the saved state counts as clean).
    bool dirty() const { return revision_ != savedRevision_; }
    // A number for the mesh's current state: equal numbers, equal meshes (for caches of what is drawn of it).
    long long revision() const { return revision_; }
    // writeObj (atomic) to `path`, or to path() when empty; then the document is clean and path() is `path`.
    void save(const std::string& path = "");

private:
    void changed(long long revision);
    RawPolygonMesh mesh_;
    double floorHeight_ = 0.0;
    std::string path_;
    EditHistory history_;
    NavMeshReport report_;
    // Each state gets a fresh number; undo/redo restore the number of the state they go back to.
    long long revision_ = 0, savedRevision_ = 0, nextRevision_ = 1;
    std::vector<long long> undoRevisions_, redoRevisions_;
};

}  // namespace foldvr
