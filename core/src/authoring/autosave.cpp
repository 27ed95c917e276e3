// The editor's side file of unsaved edits (autosave.h): one JSON document holding the project as edited and the
// mesh's OBJ text, so a recovery reads back exactly what was being edited.
#include "foldvr/core/authoring/autosave.h"

#include <chrono>
#include <ctime>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "foldvr/core/project/atomic_file.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

constexpr const char* kFormat = "foldvr-autosave";
constexpr int kVersion = 1;
constexpr size_t kMaxAutosaveBytes = size_t(1) << 30;  // as ObjLimits' largest mesh file: anything above is not ours

std::string utcNow() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

}  // namespace

std::string autosavePath(const std::string& projectFile) { return projectFile + ".autosave"; }

void writeAutosave(const Project& edited, const RawPolygonMesh* editedMesh) {
    const std::string path = autosavePath(edited.file);
    nlohmann::json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    j["saved_at"] = utcNow();
    j["project"] = nlohmann::json::parse(projectToJson(edited));
    j["navmesh_obj"] = editedMesh ? nlohmann::json(objText(*editedMesh, path)) : nlohmann::json(nullptr);
    writeFileAtomically(path, j.dump(1));
}

std::optional<RecoveredEdits> readAutosave(const std::string& projectFile) {
    const std::string path = autosavePath(projectFile);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return std::nullopt;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) throw InputError(path, "cannot read the autosave: " + ec.message());
    if (size > kMaxAutosaveBytes) throw InputError(path, "the autosave is larger than 1 GiB: not one of ours");
    try {
        const nlohmann::json j = nlohmann::json::parse(readWholeFile(path));
        if (!j.is_object() || j.value("format", "") != kFormat)
            throw InputError(path, "not a FoldVR autosave (format is not \"foldvr-autosave\")");
        if (j.value("version", 0) != kVersion)
            throw InputError(path, "autosave version " + j.value("version", nlohmann::json(0)).dump() + " is not supported");
        RecoveredEdits edits;
        edits.savedAt = j.at("saved_at").get<std::string>();
        edits.project = parseProject(j.at("project").dump(), path);
        edits.project.file = std::filesystem::absolute(projectFile).lexically_normal().string();
        const nlohmann::json& obj = j.at("navmesh_obj");
        if (!obj.is_null()) edits.navmesh = parseObj(obj.get<std::string>(), path + " (navigation mesh)");
        return edits;
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path, std::string("corrupt autosave: ") + e.what());
    }
}

void discardAutosave(const std::string& projectFile) {
    std::error_code ec;
    std::filesystem::remove(autosavePath(projectFile), ec);
}

}  // namespace foldvr
