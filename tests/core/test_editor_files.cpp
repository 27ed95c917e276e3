// The editor's file services without a GUI (docs/editor.md "Files"): the autosave side file and its recovery, and the
// recent-projects list.
#include <gtest/gtest.h>

#include <filesystem>

#include "foldvr/core/authoring/autosave.h"
#include "foldvr/core/authoring/recent_projects.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/project.h"
#include "foldvr/runtime/errors.h"
#include "test_support.h"

namespace foldvr {
namespace {

namespace fs = std::filesystem;

RawPolygonMesh twoQuads() {
    RawPolygonMesh m;
    m.vertices = {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}, {2, 0, 1}, {2.000000000001, 0, 0.1 + 0.2}};
    m.faces = {{0, 1, 2, 3}, {3, 2, 4, 5}};
    return m;
}

Project projectIn(const fs::path& dir) {
    Project p = makeProject((dir / "p.foldvr").string(), (dir / "scene.gltf").string(), (dir / "mesh.obj").string(),
                            PhysicalSpace{});
    saveProject(p, p.file);
    return p;
}

TEST(Autosave, RecoversTheEditedProjectAndMeshExactly) {
    const fs::path dir = test::scratchDir();
    Project edited = projectIn(dir);
    const std::string savedBytes = test::readFile(edited.file);
    edited.space.width = 5.25;
    edited.fold.boundaryGain = 7.5;
    const RawPolygonMesh mesh = twoQuads();
    EXPECT_FALSE(readAutosave(edited.file).has_value());
    writeAutosave(edited, &mesh);
    EXPECT_TRUE(test::readFile(edited.file) == savedBytes) << "an autosave must not touch the project file";
    const auto recovered = readAutosave(edited.file);
    ASSERT_TRUE(recovered.has_value());
    EXPECT_EQ(projectToJson(recovered->project), projectToJson(edited));
    EXPECT_EQ(recovered->project.file, edited.file);
    ASSERT_TRUE(recovered->navmesh.has_value());
    EXPECT_EQ(recovered->navmesh->vertices, mesh.vertices);  // bit for bit, the odd doubles included
    EXPECT_EQ(recovered->navmesh->faces, mesh.faces);
    EXPECT_EQ(recovered->savedAt.size(), 20u) << recovered->savedAt;  // YYYY-MM-DDThh:mm:ssZ

    writeAutosave(edited, nullptr);  // only the project was edited
    EXPECT_FALSE(readAutosave(edited.file)->navmesh.has_value());
    discardAutosave(edited.file);
    EXPECT_FALSE(fs::exists(autosavePath(edited.file)));
    EXPECT_FALSE(readAutosave(edited.file).has_value());
}

TEST(Autosave, ACorruptSideFileIsAnErrorNamingIt) {
    const fs::path dir = test::scratchDir();
    const Project p = projectIn(dir);
    for (const std::string& bytes : {std::string("{\"format\": \"foldvr-autosave\", \"version\": 1, \"saved"),
                                    std::string("{\"format\": \"something else\"}"), std::string("[1, 2]"),
                                    std::string("{\"format\": \"foldvr-autosave\", \"version\": 99}")}) {
        test::writeFile(autosavePath(p.file), bytes);
        try {
            readAutosave(p.file);
            ADD_FAILURE() << "accepted: " << bytes;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("p.foldvr.autosave"), std::string::npos) << e.what();
        }
    }
}

TEST(RecentProjects, NewestFirstWithoutDuplicatesCappedAndKept) {
    const fs::path dir = test::scratchDir();
    const std::string store = (dir / "config" / "foldvr" / "recent.json").string();
    {
        RecentProjects recent(store);
        EXPECT_TRUE(recent.paths().empty());
        for (int i = 0; i < 12; ++i) recent.add((dir / ("p" + std::to_string(i) + ".foldvr")).string());
        recent.add((dir / "sub" / ".." / "p5.foldvr").string());  // the same file, spelled differently
        ASSERT_EQ(recent.paths().size(), RecentProjects::kMaxEntries);
        EXPECT_EQ(recent.paths()[0], (dir / "p5.foldvr").string());
        EXPECT_EQ(recent.paths()[1], (dir / "p11.foldvr").string());
        EXPECT_EQ(recent.problem(), "");
    }
    RecentProjects reloaded(store);
    ASSERT_EQ(reloaded.paths().size(), RecentProjects::kMaxEntries);
    EXPECT_EQ(reloaded.paths()[0], (dir / "p5.foldvr").string());
    EXPECT_EQ(std::count(reloaded.paths().begin(), reloaded.paths().end(), (dir / "p5.foldvr").string()), 1);
    EXPECT_EQ(std::count(reloaded.paths().begin(), reloaded.paths().end(), (dir / "p0.foldvr").string()), 0);
    reloaded.remove((dir / "p5.foldvr").string());
    EXPECT_EQ(RecentProjects(store).paths()[0], (dir / "p11.foldvr").string());
}

TEST(RecentProjects, AnUnreadableListStartsEmptyAndSaysWhy) {
    const fs::path dir = test::scratchDir();
    const std::string store = (dir / "recent.json").string();
    test::writeFile(store, "{\"projects\": [\"/a.foldvr\", ");
    RecentProjects recent(store);
    EXPECT_TRUE(recent.paths().empty());
    EXPECT_NE(recent.problem().find("recent.json"), std::string::npos) << recent.problem();
    recent.add((dir / "b.foldvr").string());
    EXPECT_EQ(RecentProjects(store).paths(), std::vector<std::string>{(dir / "b.foldvr").string()});
}

}  // namespace
}  // namespace foldvr

namespace foldvr {
namespace {

TEST(SaveAs, TheRelocatedProjectFindsTheSameSceneAndKeepsEveryParameter) {
    const fs::path dir = test::scratchDir();
    Project p = projectIn(dir);
    p.bake.salienceWeight = 0.123;
    p.fold.boundaryGain = 7.0;
    p.space.width = 6.5;
    const std::string newFile = (dir / "elsewhere" / "deeper" / "copy.foldvr").string();
    const Project q = relocatedProject(p, newFile, navmeshPathBeside(newFile));
    EXPECT_EQ(q.file, newFile);
    EXPECT_EQ(q.scenePath(), p.scenePath());
    EXPECT_EQ(q.scene, "../../scene.gltf");
    EXPECT_EQ(q.navmeshPath(), (dir / "elsewhere" / "deeper" / "copy.navmesh.obj").string());
    EXPECT_EQ(q.navmesh, "copy.navmesh.obj");
    EXPECT_EQ(q.bake.salienceWeight, 0.123);
    EXPECT_EQ(q.fold.boundaryGain, 7.0);
    EXPECT_EQ(q.space.width, 6.5);
}

}  // namespace
}  // namespace foldvr
