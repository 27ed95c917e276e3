#pragma once
// A small project for the CLI tests: an L-shaped corridor one 1 m quad wide on the sample scene's warehouse floor,
// baked coarsely (2 m viewpoints, 64 px views, 16 px sensitivity maps) so a bake and fold take seconds.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/cli_support.h"

namespace foldvr::test {

// The corridor at y = -7.5: 10 m along +z (x in [30, 31], z from 4 to 14), then 6 m along +x (z in [13, 14]).
inline void writeCorridor(const std::filesystem::path& path) {
    std::string obj;
    auto v = [&](double x, double z) { obj += "v " + std::to_string(x) + " -7.5 " + std::to_string(z) + "\n"; };
    for (int i = 0; i <= 10; ++i) v(30, 4 + i), v(31, 4 + i);
    for (int i = 1; i <= 6; ++i) v(31 + i, 13), v(31 + i, 14);
    // Quads counter-clockwise seen from +Y: (x0,z0) -> (x0,z1) -> (x1,z1) -> (x1,z0).
    auto f = [&](int a, int b, int c, int d) {
        obj += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
    };
    for (int i = 0; i < 10; ++i) f(2 * i + 1, 2 * i + 3, 2 * i + 4, 2 * i + 2);
    // Leg 2: the first quad shares the corner quad's east edge (31,13)-(31,14) = vertices 20 and 22.
    int west13 = 20, west14 = 22;
    for (int i = 0; i < 6; ++i) {
        f(west13, west14, 24 + 2 * i, 23 + 2 * i);
        west13 = 23 + 2 * i, west14 = 24 + 2 * i;
    }
    writeFile(path, obj);
}

// `dir`/corridor.foldvr over the corridor with a physical space of `space` ("WxD").
inline std::string corridorProject(const std::filesystem::path& dir, const std::string& space = "4x4") {
    std::filesystem::create_directories(dir);
    writeCorridor(dir / "corridor.obj");
    const std::string project = (dir / "corridor.foldvr").string();
    const auto r = runFoldvr("new " + project + " --scene " + sample("scene.gltf") + " --navmesh " + (dir / "corridor.obj").string() +
                             " --space " + space);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    nlohmann::json j = nlohmann::json::parse(readFile(project));
    j["bake"]["viewpoint_spacing"] = 2.0;
    j["bake"]["view_resolution"] = 64;
    j["fold"]["sensitivity_resolution"] = 16;
    writeFile(project, j.dump(2));
    return project;
}

}  // namespace foldvr::test
