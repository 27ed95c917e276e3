#pragma once
// Text blocks the subcommands print, shared so that every command reports the same way.
#include <string>

namespace foldvr {
struct SceneStatistics;
class NavMesh;
}  // namespace foldvr

namespace foldvr::cli {

std::string formatSceneStatistics(const SceneStatistics& s);
std::string formatNavMeshStatistics(const NavMesh& navmesh);

}  // namespace foldvr::cli
