#pragma once
// A FoldVR project: which scene and navigation mesh, the physical space, and every parameter. Stored as versioned
// JSON (docs/formats.md); paths inside are relative to the project file. Derived results live in a folder beside
// it (derived_results.h).
#include <string>
#include <vector>

#include "foldvr/core/project/parameters.h"
#include "foldvr/core/project/physical_space.h"

namespace foldvr {

inline constexpr int kProjectFormatVersion = 1;

struct Project {
    std::string scene;    // path of the glTF scene, as written in the file (relative to the project's folder)
    std::string navmesh;  // path of the navigation-mesh OBJ, likewise
    PhysicalSpace space;
    BakeParameters bake;
    FoldParameters fold;
    RenderParameters render;
    WalkParameters walk;
    EvaluationParameters evaluation;

    // Set by loadProject / saveProject: the absolute path of the project file.
    std::string file;
    // Set by parseProject: what reading changed in an older file (fields no longer used, dropped at the next save),
    // one sentence each, for the caller to tell the designer.
    std::vector<std::string> migrationNotes;

    std::string folder() const;                              // the project file's folder (absolute)
    std::string resolve(const std::string& relative) const;  // relative to folder(); absolute paths unchanged
    std::string scenePath() const { return resolve(scene); }
    std::string navmeshPath() const { return resolve(navmesh); }
    std::string derivedFolder() const;                       // "<project file>.d"
};

// Serialisation. parseProject throws InputError(sourceName, "<field>: <problem>") for a missing field, a wrong
// type, a value outside its limits, malformed JSON or an unsupported version.
std::string projectToJson(const Project& project);
Project parseProject(const std::string& json, const std::string& sourceName);

Project loadProject(const std::string& path);
// Atomic; sets project.file. Paths already stored stay as they are (they are relative to the project's folder).
void saveProject(Project& project, const std::string& path);

// A new project for a scene and navigation mesh given relative to the working folder; both are stored relative to
// the project file's folder.
Project makeProject(const std::string& projectPath, const std::string& scenePath, const std::string& navmeshPath,
                    const PhysicalSpace& space);

// Save As: the project as it would be stored at `newFile`, every parameter kept, the scene path re-expressed
// relative to the new folder and the navigation mesh at `newNavmesh` (relative to the working folder or absolute).
// Nothing is written.
Project relocatedProject(const Project& project, const std::string& newFile, const std::string& newNavmesh);
// Where Save As and New put a project's own navigation mesh: "<folder>/<project stem>.navmesh.obj".
std::string navmeshPathBeside(const std::string& projectFile);

// Range checks of every parameter (also applied by parseProject); throws InputError(sourceName, ...).
void validateParameters(const Project& project, const std::string& sourceName);

}  // namespace foldvr

namespace foldvr {

class Context;

// Creates a project for a scene and navigation mesh: both are loaded and validated first (InputError otherwise),
// the physical space is centred on the navigation mesh's bounds (docs/pipeline.md "Step 2": start from M as it is,
// centred on P), and the project is saved atomically. Refuses to overwrite an existing file unless `overwrite`.
Project createProject(const std::string& projectPath, const std::string& scenePath, const std::string& navmeshPath,
                      PhysicalSpace space, bool overwrite, Context& context);
// A new project over a scene that has no navigation mesh yet: one is generated from the scene's walkable floor with
// the default parameters (navmesh_autogen.h) and written beside the project (navmeshPathBeside), for the designer
// to edit. With `pathWidth` > 0 it is a path network of that width (navmesh_autogen.h: generatePathNetwork) and the
// project folds keeping walking length (FoldParameters::keepWalkingLength). Refuses to overwrite either file
// unless `overwrite`.
Project createProjectWithGeneratedNavMesh(const std::string& projectPath, const std::string& scenePath,
                                          PhysicalSpace space, bool overwrite, Context& context, double pathWidth = 0.0);

}  // namespace foldvr
