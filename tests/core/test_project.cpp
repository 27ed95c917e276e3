#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "foldvr/core/project/atomic_file.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/project.h"
#include "foldvr/runtime/errors.h"
#include "test_support.h"

using namespace foldvr;
namespace fs = std::filesystem;

namespace {

Project changedProject() {
    Project p;
    p.scene = "scene/scene.gltf";
    p.navmesh = "navmesh.obj";
    p.space.width = 5.5;
    p.space.depth = 3.25;
    p.space.centre = {1.5, -2.0};
    p.space.rotationDegrees = 30.0;
    p.bake.edgeWeight = 0.9;
    p.bake.viewResolution = 128;
    p.fold.boundaryGain = 3.0;
    p.fold.keepWalkingLength = true;
    p.render.refinement = false;
    p.render.shownFacesOnly = false;
    p.walk.speed = 1.4;
    p.evaluation.gainHigh = 1.3;
    return p;
}

// A copy of the sample project's inputs in a scratch folder, with a saved project beside them.
Project sampleProjectIn(const fs::path& dir) {
    const fs::path sample = test::sourcePath("projects/underworks_warehouse");
    fs::copy(sample / "scene.gltf", dir / "scene.gltf");
    fs::copy(sample / "scene.bin", dir / "scene.bin");
    fs::copy(sample / "textures", dir / "textures", fs::copy_options::recursive);
    fs::copy(sample / "navmesh.obj", dir / "navmesh.obj");
    RecordingContext context;
    return createProject((dir / "p.foldvr").string(), (dir / "scene.gltf").string(), (dir / "navmesh.obj").string(),
                         PhysicalSpace{}, false, context);
}

}  // namespace

// Older files carry the stiffness set and the damping of the paper's dynamics: they load, say that the fields are no
// longer used, and leave the file at the next save.
TEST(Project, AnOlderFileWithTheStiffnessSetAndDampingLoadsAndSaysTheyAreDropped) {
    const auto path = (test::scratchDir() / "old.foldvr").string();
    Project p = changedProject();
    saveProject(p, path);
    nlohmann::json old = nlohmann::json::parse(test::readFile(path));
    old["fold"]["stiffness_set"] = {0.5, 1.0, 2.0, 4.0};
    old["fold"]["damping"] = 0.5;
    test::writeFile(path, old.dump(2));
    Project loaded = loadProject(path);
    ASSERT_EQ(loaded.migrationNotes.size(), 2u);
    EXPECT_NE(loaded.migrationNotes[0].find("fold.stiffness_set is no longer used"), std::string::npos);
    EXPECT_NE(loaded.migrationNotes[1].find("fold.damping is no longer used"), std::string::npos);
    EXPECT_EQ(projectToJson(loaded), projectToJson(p));
    saveProject(loaded, path);
    const std::string saved = test::readFile(path);
    EXPECT_EQ(saved.find("stiffness_set"), std::string::npos);
    EXPECT_EQ(saved.find("damping"), std::string::npos);
    EXPECT_TRUE(loadProject(path).migrationNotes.empty());
}

TEST(Project, AnOlderFileWithThePapersSymbolsLoadsTheirValuesAndKeepsItsResultsFresh) {
    const auto dir = test::scratchDir();
    const auto path = (dir / "symbols.foldvr").string();
    std::filesystem::create_directories(dir / "scene");
    test::writeFile(dir / "scene" / "scene.gltf", "{}");  // what the fingerprints read: bytes, not a scene
    test::writeFile(dir / "navmesh.obj", "v 0 0 0\n");
    Project p = changedProject();
    p.bake.salienceWeight = 1.25, p.bake.detailWeight = 0.75, p.fold.sensitivityExponent = 2.5;
    saveProject(p, path);
    const std::string bakeFingerprint = inputFingerprint(p, Stage::Bake), foldFingerprint = inputFingerprint(p, Stage::Fold);
    // The same project as files were written before the renaming: w1..w6 and a.
    nlohmann::json old = nlohmann::json::parse(test::readFile(path));
    const std::pair<const char*, const char*> bakeNames[] = {{"salience_weight", "w1"}, {"salience_offset", "w2"}, {"edge_weight", "w3"},
                                                             {"line_weight", "w4"}, {"corner_weight", "w5"}, {"detail_weight", "w6"}};
    for (const auto& [now, before] : bakeNames) {
        old["bake"][before] = old["bake"][now];
        old["bake"].erase(now);
    }
    old["fold"]["a"] = old["fold"]["sensitivity_exponent"];
    old["fold"].erase("sensitivity_exponent");
    test::writeFile(path, old.dump(2));
    Project loaded = loadProject(path);
    EXPECT_EQ(loaded.bake.salienceWeight, 1.25);
    EXPECT_EQ(loaded.bake.detailWeight, 0.75);
    EXPECT_EQ(loaded.fold.sensitivityExponent, 2.5);
    ASSERT_EQ(loaded.migrationNotes.size(), 2u);
    EXPECT_NE(loaded.migrationNotes[0].find("w1 -> salience_weight"), std::string::npos) << loaded.migrationNotes[0];
    EXPECT_NE(loaded.migrationNotes[1].find("a -> sensitivity_exponent"), std::string::npos) << loaded.migrationNotes[1];
    // Stamps written before the renaming still match: the fingerprints read the renamed fields under the old names.
    EXPECT_EQ(inputFingerprint(loaded, Stage::Bake), bakeFingerprint);
    EXPECT_EQ(inputFingerprint(loaded, Stage::Fold), foldFingerprint);
    saveProject(loaded, path);
    const std::string saved = test::readFile(path);
    EXPECT_NE(saved.find("\"salience_weight\""), std::string::npos);
    EXPECT_EQ(saved.find("\"w1\""), std::string::npos);
    EXPECT_TRUE(loadProject(path).migrationNotes.empty());
}

TEST(Project, SaveAndLoadRoundTripEveryField) {
    const auto path = (test::scratchDir() / "p.foldvr").string();
    Project p = changedProject();
    saveProject(p, path);
    const Project q = loadProject(path);
    EXPECT_EQ(projectToJson(q), projectToJson(p));
    EXPECT_EQ(q.scene, "scene/scene.gltf");
    EXPECT_DOUBLE_EQ(q.space.rotationDegrees, 30.0);
    EXPECT_EQ(q.fold.boundaryGain, 3.0);
    EXPECT_TRUE(q.fold.keepWalkingLength);
    EXPECT_FALSE(q.render.refinement);
    EXPECT_FALSE(q.render.shownFacesOnly);
    EXPECT_TRUE(q.render.occlusionAlongMesh);
    EXPECT_EQ(q.file, fs::absolute(path).lexically_normal().string());
}

TEST(Project, PathsResolveRelativeToTheProjectFile) {
    const auto dir = test::scratchDir();
    Project p = changedProject();
    saveProject(p, (dir / "p.foldvr").string());
    EXPECT_EQ(p.scenePath(), (dir / "scene/scene.gltf").lexically_normal().string());
    EXPECT_EQ(p.derivedFolder(), (dir / "p.foldvr.d").string());
}

TEST(Project, EveryMissingFieldIsNamed) {
    // Remove each leaf field in turn: the error must name it.
    const nlohmann::json full = nlohmann::json::parse(projectToJson(changedProject()));
    int checked = 0;
    for (auto& [group, value] : full.items()) {
        if (!value.is_object()) continue;
        for (auto& [key, ignored] : value.items()) {
            nlohmann::json broken = full;
            broken[group].erase(key);
            if (group == "render" && (key == "fog_distance" || key == "fog_grey")) {
                // Added later: files written before it load with the default.
                const Project p = parseProject(broken.dump(), "old.foldvr");
                EXPECT_EQ(key == "fog_distance" ? p.render.fogDistance : p.render.fogGrey,
                          key == "fog_distance" ? RenderParameters{}.fogDistance : RenderParameters{}.fogGrey);
                continue;
            }
            if (group == "render" && (key == "occlusion_along_mesh" || key == "shown_faces_only" || key == "homes_per_frame")) {
                // Added later too: older projects get the default rendering (docs/method.md "Which faces a pixel shows").
                const Project p = parseProject(broken.dump(), "old.foldvr");
                if (key == "homes_per_frame")
                    EXPECT_FALSE(p.render.homesPerFrame);  // the paper's homes, as older projects were drawn
                else
                    EXPECT_TRUE(key == "occlusion_along_mesh" ? p.render.occlusionAlongMesh : p.render.shownFacesOnly);
                continue;
            }
            if (group == "render" && key == "rigid_view") {
                // Added later: older projects get the default, the rigid view (docs/method.md "The rigid view").
                EXPECT_TRUE(parseProject(broken.dump(), "old.foldvr").render.rigidView);
                continue;
            }
            if (group == "fold" && key == "keep_walking_length") {
                const Project p = parseProject(broken.dump(), "old.foldvr");
                EXPECT_FALSE(p.fold.keepWalkingLength);  // older projects fold as they did: mass-spring
                continue;
            }
            if (group == "fold" && key == "walking_weight") {
                const Project p = parseProject(broken.dump(), "old.foldvr");
                EXPECT_EQ(p.fold.walkingWeight, FoldParameters{}.walkingWeight);  // added later: the default
                continue;
            }
            if (group == "fold" && key == "bending_weight") {
                const Project p = parseProject(broken.dump(), "old.foldvr");
                EXPECT_EQ(p.fold.bendingWeight, FoldParameters{}.bendingWeight);  // added later
                continue;
            }
            if (group == "fold" && key == "crease_weight") {
                const Project p = parseProject(broken.dump(), "old.foldvr");
                EXPECT_EQ(p.fold.creaseWeight, FoldParameters{}.creaseWeight);  // added later
                continue;
            }
            if (group == "fold" && key == "crease_angle") {
                const Project p = parseProject(broken.dump(), "old.foldvr");
                EXPECT_EQ(p.fold.creaseAngleDegrees, FoldParameters{}.creaseAngleDegrees);  // added later
                continue;
            }
            if (group == "fold" && key == "max_pair_angle_change") {
                const Project p = parseProject(broken.dump(), "old.foldvr");
                EXPECT_EQ(p.fold.maxPairAngleChangeDegrees, FoldParameters{}.maxPairAngleChangeDegrees);  // added later
                continue;
            }
            try {
                parseProject(broken.dump(), "broken.foldvr");
                ADD_FAILURE() << group << "." << key << " not required";
            } catch (const InputError& e) {
                EXPECT_NE(std::string(e.what()).find(group + "." + key), std::string::npos) << e.what();
                EXPECT_NE(std::string(e.what()).find("broken.foldvr"), std::string::npos);
                EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos);
            }
            ++checked;
        }
    }
    EXPECT_GT(checked, 40);
}

TEST(Project, OutOfRangeAndWrongTypesAreRefused) {
    nlohmann::json j = nlohmann::json::parse(projectToJson(changedProject()));
    j["bake"]["view_resolution"] = 5;
    EXPECT_THROW(parseProject(j.dump(), "p"), InputError);
    j = nlohmann::json::parse(projectToJson(changedProject()));
    j["fold"]["sensitivity_exponent"] = "one";
    EXPECT_THROW(parseProject(j.dump(), "p"), InputError);
    j = nlohmann::json::parse(projectToJson(changedProject()));
    j["version"] = 99;
    EXPECT_THROW(parseProject(j.dump(), "p"), InputError);
    EXPECT_THROW(parseProject("{ not json", "p"), InputError);
    EXPECT_THROW(parseProject("[1, 2]", "p"), InputError);
}

TEST(Project, AFailedSaveLeavesTheOldProject) {
    const auto path = (test::scratchDir() / "p.foldvr").string();
    Project p = changedProject();
    saveProject(p, path);
    const std::string before = readWholeFile(path);
    Project bad = p;
    bad.render.rMin = bad.render.rMax + 1.0;  // invalid: refused before anything is written
    EXPECT_THROW(saveProject(bad, path), InputError);
    EXPECT_EQ(readWholeFile(path), before);
}

TEST(Project, CreateCentresTheSpaceOnTheNavigationMesh) {
    const Project p = sampleProjectIn(test::scratchDir());
    // projects/underworks_warehouse/SOURCE.md: bounding box x [24, 47], z [0.5, 26].
    EXPECT_NEAR(p.space.centre.x, 35.5, 1e-9);
    EXPECT_NEAR(p.space.centre.y, 13.25, 1e-9);
    EXPECT_EQ(p.scene, "scene.gltf");
}

TEST(Project, CreateRefusesToOverwrite) {
    const auto dir = test::scratchDir();
    sampleProjectIn(dir);
    RecordingContext context;
    EXPECT_THROW(createProject((dir / "p.foldvr").string(), (dir / "scene.gltf").string(), (dir / "navmesh.obj").string(),
                               PhysicalSpace{}, false, context),
                 InputError);
}

TEST(DerivedResults, StaleWhenAnInputChanges) {
    const auto dir = test::scratchDir();
    Project p = sampleProjectIn(dir);
    const DerivedResults results(p);
    EXPECT_EQ(results.status(Stage::Bake), ResultStatus::Missing);
    results.markFresh(Stage::Bake);
    results.markFresh(Stage::Fold);
    EXPECT_EQ(results.status(Stage::Bake), ResultStatus::Fresh);
    EXPECT_EQ(results.status(Stage::Fold), ResultStatus::Fresh);

    // A fold parameter makes the fold stale but not the bake.
    p.fold.sensitivityExponent = 2.0;
    EXPECT_EQ(results.status(Stage::Bake), ResultStatus::Fresh);
    EXPECT_EQ(results.status(Stage::Fold), ResultStatus::Stale);
    p.fold.sensitivityExponent = 1.0;
    EXPECT_EQ(results.status(Stage::Fold), ResultStatus::Fresh);

    // A changed texture makes the bake and everything after it stale.
    test::writeFile(dir / "textures" / "acc_dm3_concrt.jpg", "changed");
    EXPECT_EQ(results.status(Stage::Bake), ResultStatus::Stale);
    EXPECT_EQ(results.status(Stage::Fold), ResultStatus::Stale);
}

TEST(PhysicalSpace, ContainsAndClosestPointFollowTheRotation) {
    PhysicalSpace s;
    s.width = 4;
    s.depth = 2;
    s.centre = {10, 0};
    s.rotationDegrees = 90;  // width now runs along z
    EXPECT_TRUE(s.contains({10, 1.9}));
    EXPECT_FALSE(s.contains({11.5, 0}));
    EXPECT_NEAR(s.distanceOutside({13, 0}), 2.0, 1e-12);
    const glm::dvec2 c = s.closestPoint({13, 0});
    EXPECT_NEAR(c.x, 11.0, 1e-12);
    EXPECT_NEAR(c.y, 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(s.distanceOutside({10, 0}), 0.0);
}

TEST(PhysicalSpace, ParsesSizes) {
    EXPECT_DOUBLE_EQ(parseSpaceSize("4x4").width, 4.0);
    EXPECT_DOUBLE_EQ(parseSpaceSize("3.5x6").depth, 6.0);
    EXPECT_THROW(parseSpaceSize("4"), InputError);
    EXPECT_THROW(parseSpaceSize("0x4"), InputError);
    EXPECT_THROW(parseSpaceSize("ax4"), InputError);
}
