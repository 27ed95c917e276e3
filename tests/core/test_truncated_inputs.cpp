// Every loader refuses a truncated copy of a valid file at every length with an InputError: no crash, no hang
// (meshoptimizer's truncated-input loops). The sanitizer build (.ci/sanitize) runs these too; the package's loop is in
// tests/runtime/test_package_format.cpp.
#include <gtest/gtest.h>

#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/project.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/runtime/errors.h"
#include "test_support.h"

using namespace foldvr;

TEST(TruncatedInputs, GltfTextAtEveryLength) {
    const std::string bytes = test::readFile(test::dataPath("gltf/two_cubes_and_triangle.gltf"));
    const std::string path = (test::scratchDir() / "t.gltf").string();
    for (size_t length = 0; length < bytes.size(); ++length) {
        test::writeFile(path, bytes.substr(0, length));
        RecordingContext context;
        EXPECT_THROW(loadGltf(path, context), InputError) << "length " << length;
    }
}

TEST(TruncatedInputs, NavMeshObjAtEveryLineBoundaryNeverCrashes) {
    // A truncated OBJ can still be a valid smaller mesh (cut after a face line): it must either load or be refused
    // with an InputError, at every length.
    const std::string bytes = test::readFile(test::dataPath("navmesh/valid/L_shape.obj"));
    const std::string path = (test::scratchDir() / "t.obj").string();
    size_t refused = 0;
    for (size_t length = 0; length < bytes.size(); ++length) {
        test::writeFile(path, bytes.substr(0, length));
        try {
            NavMesh::load(path);
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
            ++refused;
        }
    }
    EXPECT_GT(refused, bytes.size() / 2);
}

TEST(TruncatedInputs, ProjectAtEveryLength) {
    Project p;
    p.scene = "scene.gltf";
    p.navmesh = "navmesh.obj";
    const std::string bytes = projectToJson(p);
    for (size_t length = 0; length + 2 < bytes.size(); ++length)
        EXPECT_THROW(parseProject(bytes.substr(0, length), "p.foldvr"), InputError) << "length " << length;
}

TEST(TruncatedInputs, FeatureMapAtEveryLength) {
    const std::string bytes = test::readFile(test::sourcePath("tests/fuzz/corpus/feature_map/4x4_one_page.bin"));
    ASSERT_EQ(decodeFeatureMap(bytes, "f.bin").map.f.size(), 16u);  // whole, it loads
    for (size_t length = 0; length < bytes.size(); ++length)
        EXPECT_THROW(decodeFeatureMap(bytes.substr(0, length), "f.bin"), InputError) << "length " << length;
}
