#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <glm/geometric.hpp>

#include "foldvr/core/project/context.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/runtime/errors.h"
#include "test_support.h"

using namespace foldvr;

namespace {

// tests/data/gltf/two_cubes_and_triangle: a unit cube at x = 10 (indexed, with normals), its child scaled by 2,
// a points primitive (skipped), a non-indexed triangle without normals lifted to y = 5, a material whose texture
// file is missing.
void expectTwoCubesAndTriangle(const Scene& scene) {
    const SceneStatistics s = scene.statistics();
    EXPECT_EQ(s.triangles, 25u);
    EXPECT_EQ(s.materials, 1u);
    EXPECT_NEAR(s.surfaceArea, 6.0 + 24.0 + 0.5, 1e-4);
    EXPECT_NEAR(s.bounds.lo.x, 0.0, 1e-6);
    EXPECT_NEAR(s.bounds.lo.y, -1.0, 1e-6);
    EXPECT_NEAR(s.bounds.lo.z, -1.0, 1e-6);
    EXPECT_NEAR(s.bounds.hi.x, 11.0, 1e-6);
    EXPECT_NEAR(s.bounds.hi.y, 5.0, 1e-6);
    EXPECT_NEAR(s.bounds.hi.z, 1.0, 1e-6);
    EXPECT_DOUBLE_EQ(s.texturedFraction, 0.0);
}

}  // namespace

TEST(GltfLoader, FlattensNodeTransformsAndCountsTriangles) {
    RecordingContext context;
    const Scene scene = loadGltf(test::dataPath("gltf/two_cubes_and_triangle.gltf"), context);
    expectTwoCubesAndTriangle(scene);
}

TEST(GltfLoader, BinaryGlbGivesTheSameScene) {
    RecordingContext context;
    expectTwoCubesAndTriangle(loadGltf(test::dataPath("gltf/two_cubes_and_triangle.glb"), context));
}

TEST(GltfLoader, SkippedPrimitiveModesAndMissingTexturesWarn) {
    RecordingContext context;
    const Scene scene = loadGltf(test::dataPath("gltf/two_cubes_and_triangle.gltf"), context);
    EXPECT_NE(context.warnings.find("not triangles"), std::string::npos) << context.warnings;
    EXPECT_NE(context.warnings.find("missing.png"), std::string::npos) << context.warnings;
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].baseColorTexture, -1);  // falls back to the base colour
    EXPECT_NEAR(scene.materials[0].baseColorFactor.x, 0.8f, 1e-6);
}

TEST(GltfLoader, ComputesNormalsWhenAbsent) {
    RecordingContext context;
    const Scene scene = loadGltf(test::dataPath("gltf/two_cubes_and_triangle.gltf"), context);
    // The last range is the triangle in the XZ plane wound (0,0,0) (1,0,0) (0,0,1): its normal is -Y.
    const DrawRange& r = scene.ranges.back();
    ASSERT_EQ(r.indexCount, 3u);
    const glm::vec3 n = scene.vertices[scene.indices[r.firstIndex]].normal;
    EXPECT_NEAR(n.y, -1.0f, 1e-6);
}

TEST(GltfLoader, KeepsGivenNormalsTransformed) {
    RecordingContext context;
    const Scene scene = loadGltf(test::dataPath("gltf/two_cubes_and_triangle.gltf"), context);
    for (const SceneVertex& v : scene.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5);
}

TEST(GltfLoader, MissingFileNamesTheFile) {
    RecordingContext context;
    try {
        loadGltf("/nonexistent/scene.gltf", context);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.gltf"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
    }
}

TEST(GltfLoader, CorruptJsonIsAnInputError) {
    RecordingContext context;
    const std::string path = test::dataPath("gltf/corrupt.gltf");
    try {
        loadGltf(path, context);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_FALSE(e.problem().empty());
    }
}

TEST(GltfLoader, AccessorLargerThanItsBufferIsRefused) {
    RecordingContext context;
    EXPECT_THROW(loadGltf(test::dataPath("gltf/accessor_overflow.gltf"), context), InputError);
}

TEST(GltfLoader, NodeCycleIsRefused) {
    RecordingContext context;
    EXPECT_THROW(loadGltf(test::dataPath("gltf/node_cycle.gltf"), context), InputError);
}

TEST(GltfLoader, EveryTruncationOfAGlbIsAnErrorNotACrash) {
    const std::string bytes = test::readFile(test::dataPath("gltf/two_cubes_and_triangle.glb"));
    const auto dir = test::scratchDir();
    const std::string path = (dir / "truncated.glb").string();
    for (size_t length = 0; length < bytes.size(); ++length) {
        test::writeFile(path, bytes.substr(0, length));
        RecordingContext context;
        EXPECT_THROW(loadGltf(path, context), InputError) << "length " << length;
    }
}

TEST(GltfLoader, RealSceneMatchesItsSourceNotes) {
    // projects/underworks_warehouse/SOURCE.md: 2843 triangles, 14 materials, bounds [23,-7.5,-0.5]-[48,10,27].
    RecordingContext context;
    const Scene scene = loadGltf(test::sourcePath("projects/underworks_warehouse/scene.gltf"), context);
    const SceneStatistics s = scene.statistics();
    EXPECT_EQ(s.triangles, 2843u);
    EXPECT_EQ(s.materials, 14u);
    EXPECT_NEAR(s.texturedFraction, 1.0, 1e-9);
    EXPECT_NEAR(s.bounds.lo.x, 23.0, 1e-3);
    EXPECT_NEAR(s.bounds.lo.y, -7.5, 1e-3);
    EXPECT_NEAR(s.bounds.lo.z, -0.5, 1e-3);
    EXPECT_NEAR(s.bounds.hi.x, 48.0, 1e-3);
    EXPECT_NEAR(s.bounds.hi.y, 10.0, 1e-3);
    EXPECT_NEAR(s.bounds.hi.z, 27.0, 1e-3);
    EXPECT_TRUE(context.warnings.empty()) << context.warnings;
}

namespace {

// The file's text with `extra` (JSON members, comma-terminated) inserted as the first members of its top object.
std::string withTopLevelMembers(const std::string& path, const std::string& extra) {
    std::ifstream in(path, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return text.insert(text.find('{') + 1, extra);
}

// A GLB holding `json` as its only chunk (padded with spaces to 4 bytes, as the container requires).
std::string glbOf(std::string json) {
    while (json.size() % 4) json += ' ';
    const auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    return "glTF" + u32(2) + u32(std::uint32_t(20 + json.size())) + u32(std::uint32_t(json.size())) + "JSON" + json;
}

}  // namespace

TEST(GltfLoader, AnUnsupportedRequiredExtensionIsNamedNotItsSymptom) {
    // What a Draco-compressed file looks like to a reader without Draco: accessors with no bufferView.
    const std::string draco = R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_draco_mesh_compression"],
        "extensionsRequired":["KHR_draco_mesh_compression"],"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0},"extensions":{"KHR_draco_mesh_compression":{"bufferView":0,"attributes":{"POSITION":0}}}}]}],
        "accessors":[{"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,1]}],
        "buffers":[{"byteLength":4,"uri":"data:application/octet-stream;base64,AAAAAA=="}],"bufferViews":[{"buffer":0,"byteLength":4}]})";
    for (const std::string& bytes : {draco, glbOf(draco)}) {
        RecordingContext context;
        try {
            parseGltf(bytes, ".", "engine.gltf", context);
            FAIL() << "no error";
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), "engine.gltf");
            EXPECT_NE(e.problem().find("KHR_draco_mesh_compression"), std::string::npos) << e.problem();
            EXPECT_NE(e.problem().find("not supported"), std::string::npos) << e.problem();
        }
    }
}

TEST(GltfLoader, ARequiredExtensionTheReaderHonoursStillLoads) {
    // KHR_mesh_quantization only widens the accessor types, which the reader converts.
    const std::string path = test::dataPath("gltf/two_cubes_and_triangle.gltf");
    const std::string bytes = withTopLevelMembers(path, R"("extensionsRequired":["KHR_mesh_quantization"],)");
    RecordingContext context;
    expectTwoCubesAndTriangle(parseGltf(bytes, std::filesystem::path(path).parent_path().string(), path, context));
}
