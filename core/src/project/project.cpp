#include "foldvr/core/project/project.h"

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "foldvr/core/project/atomic_file.h"
#include "foldvr/core/project/parameter_fields.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kFormatName = "foldvr-project";

// Writes every field of a parameter group into a JSON object.
struct FieldWriter {
    json& out;
    template <class T> void operator()(const FieldInfo& info, T& value) { out[info.key] = value; }
};

// Reads every field of a parameter group, requiring each one and checking its type and limits.
struct FieldReader {
    const json& in;
    std::string group;
    std::string source;
    std::vector<std::string>& renamed;  // "old -> new" of the fields read under an older name

    [[noreturn]] void fail(const FieldInfo& info, const std::string& problem) const {
        throw InputError(source, "field \"" + group + "." + info.key + "\": " + problem);
    }
    void checkRange(const FieldInfo& info, double v) const {
        if (!std::isfinite(v) || v < info.min || v > info.max)
            fail(info, "value " + json(v).dump() + " is outside [" + json(info.min).dump() + ", " + json(info.max).dump() + "]");
    }
    const json& field(const FieldInfo& info) const {
        auto it = in.find(info.key);
        if (it == in.end() && info.legacyKey) {
            it = in.find(info.legacyKey);
            if (it != in.end()) renamed.push_back(std::string(info.legacyKey) + " -> " + info.key);
        }
        if (it == in.end()) fail(info, "missing");
        return *it;
    }
    bool present(const FieldInfo& info) const { return in.contains(info.key) || (info.legacyKey && in.contains(info.legacyKey)); }
    bool absentButOptional(const FieldInfo& info) const { return info.optional && !present(info); }
    void operator()(const FieldInfo& info, double& value) {
        if (absentButOptional(info)) return;
        const json& j = field(info);
        if (!j.is_number()) fail(info, "must be a number");
        value = j.get<double>();
        checkRange(info, value);
    }
    void operator()(const FieldInfo& info, int& value) {
        if (absentButOptional(info)) return;
        const json& j = field(info);
        if (!j.is_number_integer()) fail(info, "must be an integer");
        const auto v = j.get<long long>();
        checkRange(info, double(v));
        value = int(v);
    }
    void operator()(const FieldInfo& info, bool& value) {
        if (absentButOptional(info)) return;
        const json& j = field(info);
        if (!j.is_boolean()) fail(info, "must be true or false");
        value = j.get<bool>();
    }
};

// Range checks on values already in memory (the editor and the CLI change them).
struct FieldChecker {
    std::string group;
    std::string source;
    void check(const FieldInfo& info, double v) const {
        if (!std::isfinite(v) || v < info.min || v > info.max)
            throw InputError(source, "parameter \"" + group + "." + info.key + "\" = " + json(v).dump() + " is outside [" +
                                         json(info.min).dump() + ", " + json(info.max).dump() + "]");
    }
    void operator()(const FieldInfo& info, double& v) const { check(info, v); }
    void operator()(const FieldInfo& info, int& v) const { check(info, v); }
    void operator()(const FieldInfo&, bool&) const {}
};

template <class Group> json writeGroup(const Group& group) {
    json out = json::object();
    Group copy = group;
    visitFields(copy, FieldWriter{out});
    return out;
}

const json& requireObject(const json& root, const std::string& key, const std::string& source) {
    auto it = root.find(key);
    if (it == root.end()) throw InputError(source, "field \"" + key + "\": missing");
    if (!it->is_object()) throw InputError(source, "field \"" + key + "\": must be an object");
    return *it;
}

template <class Group>
void readGroup(const json& root, const std::string& key, Group& group, const std::string& source, std::vector<std::string>& notes) {
    std::vector<std::string> renamed;
    visitFields(group, FieldReader{requireObject(root, key, source), key, source, renamed});
    if (renamed.empty()) return;
    std::string note = key + " fields renamed to say what they are:";
    for (size_t i = 0; i < renamed.size(); ++i) note += (i ? ", " : " ") + renamed[i];
    notes.push_back(note + " (read from the old names, written under the new ones when the project is saved)");
}

double requireNumber(const json& obj, const std::string& path, const std::string& key, const std::string& source) {
    auto it = obj.find(key);
    if (it == obj.end()) throw InputError(source, "field \"" + path + "." + key + "\": missing");
    if (!it->is_number() || !std::isfinite(it->get<double>()))
        throw InputError(source, "field \"" + path + "." + key + "\": must be a finite number");
    return it->get<double>();
}

std::string requireString(const json& obj, const std::string& key, const std::string& source) {
    auto it = obj.find(key);
    if (it == obj.end()) throw InputError(source, "field \"" + key + "\": missing");
    if (!it->is_string() || it->get<std::string>().empty()) throw InputError(source, "field \"" + key + "\": must be a non-empty string");
    return it->get<std::string>();
}

// Fields of older project files that the folding no longer reads: the minimiser gives the same folding for every
// stiffness and has no motion to damp (docs/method.md "Step 2 solved directly").
void noteDroppedFoldFields(const json& fold, std::vector<std::string>& notes) {
    for (const char* key : {"stiffness_set", "damping"})
        if (fold.contains(key))
            notes.push_back(std::string("fold.") + key +
                            " is no longer used (the folding minimises the energy, which gives the same result for every "
                            "stiffness and has no motion to damp); it is dropped when the project is saved");
}

}  // namespace

std::string Project::folder() const { return file.empty() ? fs::current_path().string() : fs::path(file).parent_path().string(); }

std::string Project::resolve(const std::string& relative) const {
    const fs::path p(relative);
    return p.is_absolute() ? p.lexically_normal().string() : (fs::path(folder()) / p).lexically_normal().string();
}

std::string Project::derivedFolder() const { return file + ".d"; }

std::string projectToJson(const Project& project) {
    json root;
    root["format"] = kFormatName;
    root["version"] = kProjectFormatVersion;
    root["scene"] = project.scene;
    root["navmesh"] = project.navmesh;
    root["physical_space"] = {{"width", project.space.width},
                              {"depth", project.space.depth},
                              {"centre", {project.space.centre.x, project.space.centre.y}},
                              {"rotation_degrees", project.space.rotationDegrees}};
    root["bake"] = writeGroup(project.bake);
    root["fold"] = writeGroup(project.fold);
    root["render"] = writeGroup(project.render);
    root["walk"] = writeGroup(project.walk);
    root["evaluation"] = writeGroup(project.evaluation);
    return root.dump(2) + "\n";
}

namespace {
Project parseProjectDocument(const std::string& text, const std::string& source);
}  // namespace

Project parseProject(const std::string& text, const std::string& source) {
    try {
        return parseProjectDocument(text, source);
    } catch (const json::exception& e) {
        // Whatever nlohmann-json throws on a document it cannot take (a number beyond double, a field of another
        // type where a string is read) is bad input, named as such.
        throw InputError(source, std::string("not a valid project file (") + e.what() + ")");
    }
}

namespace {

Project parseProjectDocument(const std::string& text, const std::string& source) {
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(source, std::string("not valid JSON (") + e.what() + ")");
    }
    if (!root.is_object()) throw InputError(source, "not a FoldVR project (the top level is not a JSON object)");
    if (root.value("format", std::string()) != kFormatName) throw InputError(source, "not a FoldVR project (field \"format\" is not \"foldvr-project\")");
    auto version = root.find("version");
    if (version == root.end() || !version->is_number_integer()) throw InputError(source, "field \"version\": missing or not an integer");
    if (version->get<long long>() > kProjectFormatVersion || version->get<long long>() < 1)
        throw InputError(source, "field \"version\": " + version->dump() + " is not supported (this FoldVR reads version 1 to " +
                                     std::to_string(kProjectFormatVersion) + ")");
    Project p;
    p.scene = requireString(root, "scene", source);
    p.navmesh = requireString(root, "navmesh", source);
    const json& space = requireObject(root, "physical_space", source);
    p.space.width = requireNumber(space, "physical_space", "width", source);
    p.space.depth = requireNumber(space, "physical_space", "depth", source);
    p.space.rotationDegrees = requireNumber(space, "physical_space", "rotation_degrees", source);
    auto centre = space.find("centre");
    if (centre == space.end()) throw InputError(source, "field \"physical_space.centre\": missing");
    if (!centre->is_array() || centre->size() != 2 || !(*centre)[0].is_number() || !(*centre)[1].is_number())
        throw InputError(source, "field \"physical_space.centre\": must be [x, z] in metres");
    p.space.centre = {(*centre)[0].get<double>(), (*centre)[1].get<double>()};
    if (!(p.space.width > 0) || !(p.space.depth > 0)) throw InputError(source, "field \"physical_space\": width and depth must be positive");
    readGroup(root, "bake", p.bake, source, p.migrationNotes);
    readGroup(root, "fold", p.fold, source, p.migrationNotes);
    noteDroppedFoldFields(root["fold"], p.migrationNotes);
    readGroup(root, "render", p.render, source, p.migrationNotes);
    readGroup(root, "walk", p.walk, source, p.migrationNotes);
    readGroup(root, "evaluation", p.evaluation, source, p.migrationNotes);
    validateParameters(p, source);
    return p;
}

}  // namespace

void validateParameters(const Project& project, const std::string& source) {
    Project copy = project;
    visitFields(copy.bake, FieldChecker{"bake", source});
    visitFields(copy.fold, FieldChecker{"fold", source});
    visitFields(copy.render, FieldChecker{"render", source});
    visitFields(copy.walk, FieldChecker{"walk", source});
    visitFields(copy.evaluation, FieldChecker{"evaluation", source});
    if (project.bake.cannyLow > project.bake.cannyHigh) throw InputError(source, "parameter \"bake.canny_low\" must not exceed \"bake.canny_high\"");
    if (project.bake.depthCannyLow > project.bake.depthCannyHigh)
        throw InputError(source, "parameter \"bake.depth_canny_low\" must not exceed \"bake.depth_canny_high\"");
    if (project.render.rMin >= project.render.rMax) throw InputError(source, "parameter \"render.r_min\" must be below \"render.r_max\"");
    if (!(project.space.width > 0) || !(project.space.depth > 0)) throw InputError(source, "the physical space needs a positive width and depth");
}

Project loadProject(const std::string& path) {
    // A project file is a few kilobytes; anything this large is not one (and would only be slow to parse).
    constexpr std::uintmax_t kMaxProjectBytes = 16u << 20;
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (!ec && size > kMaxProjectBytes)
        throw InputError(path, "is " + std::to_string(size >> 20) + " MiB: not a FoldVR project (they are a few kB; the limit is 16 MiB)");
    Project p = parseProject(readWholeFile(path), path);
    p.file = fs::absolute(path).lexically_normal().string();
    return p;
}

void saveProject(Project& project, const std::string& path) {
    validateParameters(project, path);
    writeFileAtomically(path, projectToJson(project));
    project.file = fs::absolute(path).lexically_normal().string();
}

Project makeProject(const std::string& projectPath, const std::string& scenePath, const std::string& navmeshPath,
                    const PhysicalSpace& space) {
    Project p;
    p.file = fs::absolute(projectPath).lexically_normal().string();
    const fs::path folder = fs::path(p.file).parent_path();
    p.scene = fs::relative(fs::absolute(scenePath), folder).generic_string();
    p.navmesh = fs::relative(fs::absolute(navmeshPath), folder).generic_string();
    p.space = space;
    return p;
}

}  // namespace foldvr

namespace foldvr {

Project relocatedProject(const Project& project, const std::string& newFile, const std::string& newNavmesh) {
    Project p = makeProject(newFile, project.scenePath(), newNavmesh, project.space);
    p.bake = project.bake;
    p.fold = project.fold;
    p.render = project.render;
    p.walk = project.walk;
    p.evaluation = project.evaluation;
    return p;
}

std::string navmeshPathBeside(const std::string& projectFile) {
    const fs::path p = fs::absolute(projectFile).lexically_normal();
    return (p.parent_path() / (p.stem().string() + ".navmesh.obj")).string();
}

}  // namespace foldvr
