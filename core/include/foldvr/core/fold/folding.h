#pragma once
// One folding of M into P, as every stage after the fold reads it (evaluate, export, Step 3, the editor): M', the
// masses, and what the metrics recompute from. The fold stage makes them (fold_stage.h foldingOf), `fold.json` keeps
// the project's chosen one (loadFolding), and the evaluation's caches keep both runs of each method they compare
// (evaluation.h), all through the one serializer of core/src/fold/folding_json.h.
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "foldvr/core/project/parameters.h"

namespace foldvr {

class NavMesh;

// How M is folded into P: the paper's mass-spring system (Alg. 2), or the isometric folding (isometric_fold.h, a
// SAM-style re-implementation, with FoldVR's walking term and pair limit for path networks), whose M' then goes
// through the same mapping, rendering and metrics.
enum class FoldMethod { MassSpring, Isometric };
const char* toString(FoldMethod method);  // "mass-spring", "isometric"
// Parses the names above; throws InputError("", ...) for anything else.
FoldMethod parseFoldMethod(const std::string& name);
// The method a project folds with unless told otherwise (FoldParameters::keepWalkingLength).
FoldMethod projectFoldMethod(const FoldParameters& parameters);

struct Folding {
    FoldMethod method = FoldMethod::MassSpring;
    bool featureGuidance = true;            // the guided run (feature weights for the isometric folding)
    bool fitted = false;                    // every mass inside P
    double stiffness = 0.0;                 // the k folded at (0 for the isometric folding)
    std::vector<glm::dvec2> vertices;       // M', indexed like M's vertices
    std::vector<glm::dvec2> masses;         // physical top view, NavMesh::interiorEdges order
    std::vector<double> pairAngleChange;    // degrees per spring pair (empty when read from fold.json)
    std::vector<double> springLengthRatio;  // per spring (likewise)
    size_t flippedQuads = 0, degenerateQuads = 0;
    double solverSeconds = -1.0;            // the fold solve's time when it was folded (-1: unknown); never in metrics.json
};

// The project's folding as `foldvr fold` stored it in `folder` (fold.json): M', the masses, its method and run, and
// (into `sensitivity` when given) S_i per mass. Throws InputError naming the file when it is missing, corrupt or made
// for another navigation mesh.
Folding loadFolding(const std::string& folder, const NavMesh& navmesh, std::vector<double>* sensitivity = nullptr);

}  // namespace foldvr
