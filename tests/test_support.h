#pragma once
// Helpers shared by every test suite: where test data lives and a scratch folder per test.
#include <filesystem>
#include <string>

namespace foldvr::test {

// tests/data/<relative>
std::filesystem::path dataPath(const std::string& relative);
// <repository>/<relative>, e.g. "projects/underworks_warehouse/scene.gltf"
std::filesystem::path sourcePath(const std::string& relative);
// ../shared/scenes/<name> beside the repository; empty path when the shared data is absent.
std::filesystem::path sharedScenePath(const std::string& name);
// A fresh, empty folder for the running test (removed and re-created on each call).
std::filesystem::path scratchDir();
std::string readFile(const std::filesystem::path& path);
void writeFile(const std::filesystem::path& path, const std::string& bytes);

}  // namespace foldvr::test
