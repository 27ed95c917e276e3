// The foldvr executable end to end: exit codes 0 / 1 / 2 and one-line errors naming the file and the problem.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "cli/cli_support.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/scene/image.h"

namespace fs = std::filesystem;

namespace {

using foldvr::test::runFoldvr;
using foldvr::test::sample;
using Result = foldvr::test::CommandResult;

// The last line printed, which is where the one-line error goes.
std::string lastLine(const std::string& output) {
    std::string s = output;
    while (!s.empty() && s.back() == '\n') s.pop_back();
    return s.substr(s.rfind('\n') == std::string::npos ? 0 : s.rfind('\n') + 1);
}

}  // namespace

TEST(Cli, InfoOnTheSampleSceneAgreesWithItsSourceNotes) {
    const Result r = runFoldvr("info " + sample("scene.gltf"));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("triangles: 2843"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("materials: 14"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("bounds: [23.000, -7.500, -0.500] - [48.000, 10.000, 27.000] m"), std::string::npos) << r.output;
}

TEST(Cli, InfoOnTheSampleProjectShowsItsParts) {
    const Result r = runFoldvr("info " + sample("warehouse.foldvr"));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("quads: 1690"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("walkable area: 422.50 m^2"), std::string::npos) << r.output;
    // The project's scene reads as the scene alone does.
    const Result scene = runFoldvr("info " + sample("scene.gltf"));
    const auto texturedLine = [](const std::string& out) {
        const size_t at = out.find("textured fraction:");
        return at == std::string::npos ? std::string() : out.substr(at, out.find('\n', at) - at);
    };
    EXPECT_EQ(texturedLine(r.output), "textured fraction: 1.000") << r.output;
    EXPECT_EQ(texturedLine(r.output), texturedLine(scene.output));
}

TEST(Cli, CorruptGltfIsAOneLineErrorWithExitCode1) {
    const std::string path = foldvr::test::dataPath("gltf/corrupt.gltf").string();
    const Result r = runFoldvr("info " + path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(lastLine(r.output).find(path), std::string::npos) << r.output;
}

TEST(Cli, ObjWithATriangleIsAOneLineErrorWithExitCode1) {
    const fs::path path = foldvr::test::scratchDir() / "triangle.obj";
    foldvr::test::writeFile(path, "v 0 0 0\nv 1 0 0\nv 0 0 -1\nf 1 2 3\n");
    const Result r = runFoldvr("info " + path.string());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(lastLine(r.output).find(path.string()), std::string::npos) << r.output;
    EXPECT_NE(lastLine(r.output).find("3 vertices"), std::string::npos) << r.output;
}

TEST(Cli, OverlappingNavigationMeshIsAOneLineErrorWithExitCode1) {
    const fs::path path = foldvr::test::scratchDir() / "overlap.obj";
    // Two unit squares, the second shifted by half a square: counter-clockwise seen from +Y, overlapping.
    foldvr::test::writeFile(path,
                            "v 0 0 0\nv 0 0 1\nv 1 0 1\nv 1 0 0\n"
                            "v 0.5 0 0\nv 0.5 0 1\nv 1.5 0 1\nv 1.5 0 0\nf 1 2 3 4\nf 5 6 7 8\n");
    const Result r = runFoldvr("info " + path.string());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(lastLine(r.output).find(path.string()), std::string::npos) << r.output;
    EXPECT_NE(lastLine(r.output).find("overlap"), std::string::npos) << r.output;
}

TEST(Cli, ProjectWithAMissingFieldIsAOneLineErrorWithExitCode1) {
    const fs::path dir = foldvr::test::scratchDir();
    std::string text = foldvr::test::readFile(sample("warehouse.foldvr"));
    const auto at = text.find("\"navmesh\"");
    ASSERT_NE(at, std::string::npos);
    text.erase(at, text.find('\n', at) - at + 1);
    foldvr::test::writeFile(dir / "broken.foldvr", text);
    const Result r = runFoldvr("info " + (dir / "broken.foldvr").string());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(lastLine(r.output).find("broken.foldvr"), std::string::npos) << r.output;
    EXPECT_NE(lastLine(r.output).find("\"navmesh\""), std::string::npos) << r.output;
}

TEST(Cli, UsageErrorsExitWith2) {
    EXPECT_EQ(runFoldvr("info").exitCode, 2);
    EXPECT_EQ(runFoldvr("render " + sample("warehouse.foldvr") + " --no-such-option").exitCode, 2);
    EXPECT_EQ(runFoldvr("render " + sample("warehouse.foldvr") + " --out x.png --size 0x5").exitCode, 2);
    EXPECT_EQ(runFoldvr("new p.foldvr --scene s.gltf --navmesh n.obj --space 4").exitCode, 2);
}

TEST(Cli, HelpOnEveryCommand) {
    for (const char* command : {"info", "new", "render", "editor"}) {
        const Result r = runFoldvr(std::string(command) + " --help");
        EXPECT_EQ(r.exitCode, 0) << command;
        EXPECT_NE(r.output.find("usage: foldvr"), std::string::npos) << command;
    }
}

TEST(Cli, NewThenRenderWritesARecognisableFrame) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = (dir / "p.foldvr").string();
    Result r = runFoldvr("new " + project + " --scene " + sample("scene.gltf") + " --navmesh " + sample("navmesh.obj") + " --space 5x4");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string out = (dir / "frame.png").string(), depth = (dir / "depth.png").string();
    r = runFoldvr("render " + project + " --eye 35,-5.9,13 --yaw 0 --pitch 0 --size 160x120 --out " + out + " --depth " + depth);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const foldvr::ImageRGBA8 image = foldvr::readPng(out);
    EXPECT_EQ(image.width, 160);
    EXPECT_EQ(image.height, 120);
    // Indoors, every pixel sees a surface (the hall is roofed); the textures give the frame some contrast.
    size_t drawn = 0;
    int lo = 255, hi = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            drawn += image.at(x, y)[3] == 255;
            lo = std::min<int>(lo, image.at(x, y)[1]);
            hi = std::max<int>(hi, image.at(x, y)[1]);
        }
    EXPECT_GT(drawn, size_t(image.width * image.height * 9 / 10));
    EXPECT_GT(hi - lo, 40);
    EXPECT_TRUE(fs::exists(depth));
}

// Without --navmesh the mesh is generated from the floor beside the project; a second run refuses to overwrite it.
TEST(Cli, NewWithoutANavigationMeshGeneratesOneFromTheFloor) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = (dir / "gen.foldvr").string();
    Result r = runFoldvr("new " + project + " --scene " + sample("scene.gltf"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const foldvr::Project p = foldvr::loadProject(project);
    EXPECT_EQ(p.navmesh, "gen.navmesh.obj");
    const foldvr::NavMesh mesh = foldvr::NavMesh::load(p.navmeshPath());
    EXPECT_GT(mesh.faceCount(), 100u);  // the warehouse floor is ~1,700 m^2 of 1 m cells
    const std::string meshBytes = foldvr::test::readFile(p.navmeshPath());
    r = runFoldvr("new " + (dir / "gen2.foldvr").string() + " --scene " + sample("scene.gltf"));
    EXPECT_EQ(r.exitCode, 0) << r.output;  // another project, its own mesh
    fs::remove(project);
    r = runFoldvr("new " + project + " --scene " + sample("scene.gltf"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("gen.navmesh.obj"), std::string::npos) << r.output;
    EXPECT_TRUE(foldvr::test::readFile(p.navmeshPath()) == meshBytes);
    // A whole floor folds by the paper's mass-spring and draws each face from its nearest quad.
    EXPECT_FALSE(p.fold.keepWalkingLength);
    EXPECT_FALSE(p.render.homesPerFrame);
}

TEST(Cli, NewWithPathsFoldsThemKeepingLengthAndChoosesHomesPerFrame) {
    const fs::path dir = foldvr::test::scratchDir();
    const std::string project = (dir / "paths.foldvr").string();
    const Result r = runFoldvr("new " + project + " --scene " + sample("scene.gltf") + " --paths");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const foldvr::Project p = foldvr::loadProject(project);
    EXPECT_TRUE(p.fold.keepWalkingLength);
    EXPECT_TRUE(p.render.homesPerFrame);  // docs/method.md "Homes chosen per frame"
}

TEST(Cli, EditorOpensTheSampleProjectInAWindow) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY (the test command runs ctest under Xvfb)";
    const std::string shot = (foldvr::test::scratchDir() / "editor.png").string();
    const Result r = runFoldvr("editor " + sample("warehouse.foldvr") + " --size 640x400 --frames 3 --screenshot " + shot);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const foldvr::ImageRGBA8 image = foldvr::readPng(shot);
    ASSERT_EQ(image.width, 640);
    ASSERT_EQ(image.height, 400);
    // Right of the side panel the viewport shows the scene: textured pixels, not just the clear colour (41, 43, 48).
    size_t scenePixels = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 400; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            scenePixels += std::abs(p[0] - 41) + std::abs(p[1] - 43) + std::abs(p[2] - 48) > 30;
        }
    EXPECT_GT(scenePixels, size_t(240 * 400 / 4));
}
