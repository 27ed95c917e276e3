#pragma once
// The one serializer of a Folding (folding.h) as a JSON object: what the evaluation's caches hold per run
// (docs/formats.md "evaluation_foldings.json"). Private to core: nlohmann stays out of the public headers.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "foldvr/core/fold/folding.h"

namespace foldvr {

struct MassSpringSystem;

nlohmann::json foldingJson(const Folding& folding);
// Reads a run back, checked against M and its mass-spring system (counts of vertices, masses, springs and pairs);
// throws InputError naming `path` otherwise.
Folding foldingFromJson(const nlohmann::json& run, const NavMesh& navmesh, const MassSpringSystem& system, const std::string& path);
// `expected` numbers (S_i per mass, say); throws InputError naming `path` and `what` otherwise.
std::vector<double> numbersFromJson(const nlohmann::json& array, size_t expected, const std::string& path, const char* what);

}  // namespace foldvr
