#include "foldvr/core/project/derived_results.h"
#include "foldvr/core/project/parameter_fields.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "foldvr/core/project/atomic_file.h"
#include "foldvr/core/project/project.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// FNV-1a: tiny, stable across platforms and versions; a change detector, not a cryptographic hash.
struct Fnv1a {
    std::uint64_t h = 1469598103934665603ull;
    void add(const std::string& bytes) {
        for (unsigned char c : bytes) {
            h ^= c;
            h *= 1099511628211ull;
        }
        // Separator so that ("ab","c") and ("a","bc") differ.
        h ^= 0xff;
        h *= 1099511628211ull;
    }
    std::string hex() const {
        char buf[17];
        std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
        return buf;
    }
};

std::string hashOf(const std::string& bytes) {
    Fnv1a f;
    f.add(bytes);
    return f.hex();
}

std::string stampPath(const std::string& folder, Stage stage) { return (fs::path(folder) / (std::string(stageName(stage)) + ".stamp.json")).string(); }

// The parameter groups each stage reads, as JSON text (order of keys is fixed by nlohmann's sorted objects).
// Stamps written before some parameters were renamed hold fingerprints of their old names: a fingerprint reads each
// renamed field under its old name, so the renaming alone leaves every stored result fresh.
template <class Group> json withLegacyKeys(json j) {
    Group defaults;
    visitFields(defaults, [&](const FieldInfo& info, auto&) {
        if (!info.legacyKey || !j.contains(info.key)) return;
        j[info.legacyKey] = j[info.key];
        j.erase(info.key);
    });
    return j;
}

// What the folding that keeps walking length computes beyond its parameters, named so that a folding made by an
// earlier FoldVR is stale once it changes (docs/method.md "Several starts", "A map without kinks"); the mass-spring
// folding has none.
constexpr const char* kWalkingLengthFoldRevision = "four starts";
constexpr const char* kIsometricNetRevision = ", smooth net";
constexpr const char* kCreaseTermRevision = ", crease term";  // docs/method.md "Creases": the default changed foldings
// evaluate's rows of the project's own folding changed with the net; its figures gained the steered walk's
// (docs/method.md "The steered walk").
constexpr const char* kEvaluationRevision = "own rows with the smooth net, the steered walk";
// What the rigid view turns by changed (docs/method.md "Remembered in the scene", "Fitted to the map", "Turning
// back", "Sharp turns"): walks and evaluate's visitor figures made before are stale.
constexpr const char* kRigidViewRevision = ", walking direction in the scene, fit to the map, ghosts off the shown surface, started where faced, the line walked at a turn back, the short memory at sharp turns, ghosts touching a shown face";

std::string parametersOf(const Project& p, Stage stage) {
    const json all = json::parse(projectToJson(p));
    switch (stage) {
        case Stage::Bake: return withLegacyKeys<BakeParameters>(all["bake"]).dump();
        case Stage::Fold:
            return withLegacyKeys<FoldParameters>(all["fold"]).dump() + all["physical_space"].dump() +
                   (foldsFromSeveralStarts(p.fold) ? kWalkingLengthFoldRevision : "") + (mapsThroughSmoothNet(p.fold) ? kIsometricNetRevision : "") +
                   (p.fold.keepWalkingLength && p.fold.creaseWeight > 0.0 ? kCreaseTermRevision : "");
        case Stage::Walk: return all["render"].dump() + all["walk"].dump() + kRigidViewRevision;
        case Stage::Evaluate: return all["evaluation"].dump() + kEvaluationRevision + kRigidViewRevision;
    }
    return {};
}

}  // namespace

const char* stageName(Stage stage) {
    switch (stage) {
        case Stage::Bake: return "bake";
        case Stage::Fold: return "fold";
        case Stage::Walk: return "walk";
        case Stage::Evaluate: return "evaluate";
    }
    return "?";
}

const char* toString(ResultStatus status) {
    switch (status) {
        case ResultStatus::Missing: return "missing";
        case ResultStatus::Fresh: return "fresh";
        case ResultStatus::Stale: return "stale";
    }
    return "?";
}

std::string fileFingerprint(const std::string& path) { return hashOf(readWholeFile(path)); }

std::string sceneFingerprint(const std::string& gltfPath) {
    Fnv1a f;
    const std::string bytes = readWholeFile(gltfPath);
    f.add(bytes);
    if (bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0) return f.hex();  // GLB: self-contained or not, its JSON is inside
    // A .gltf names its buffers and images by URI: a changed texture or .bin changes the scene too.
    json root = json::parse(bytes, nullptr, /*allow_exceptions=*/false);
    if (root.is_discarded()) return f.hex();
    const fs::path folder = fs::path(gltfPath).parent_path();
    for (const char* key : {"buffers", "images"}) {
        if (!root.contains(key) || !root[key].is_array()) continue;
        for (const json& item : root[key]) {
            if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
            const std::string uri = item["uri"].get<std::string>();
            if (uri.rfind("data:", 0) == 0) continue;  // embedded: already hashed with the file
            std::error_code ec;
            const fs::path file = folder / uri;
            f.add(uri);
            f.add(fs::exists(file, ec) ? readWholeFile(file.string()) : std::string("<missing>"));
        }
    }
    return f.hex();
}

std::string inputFingerprint(const Project& project, Stage stage) {
    Fnv1a f;
    switch (stage) {
        case Stage::Bake:
            f.add(sceneFingerprint(project.scenePath()));
            f.add(fileFingerprint(project.navmeshPath()));
            break;
        case Stage::Fold: f.add(inputFingerprint(project, Stage::Bake)); break;
        case Stage::Walk: f.add(inputFingerprint(project, Stage::Fold)); break;
        case Stage::Evaluate: f.add(inputFingerprint(project, Stage::Walk)); break;
    }
    f.add(parametersOf(project, stage));
    return f.hex();
}

std::string layerFingerprint(const Project& project) {
    Fnv1a f;
    f.add(sceneFingerprint(project.scenePath()));
    json layers = withLegacyKeys<BakeParameters>(json::parse(projectToJson(project))["bake"]);
    for (const char* key : {"w1", "w2", "w3", "w4", "w5", "w6", "blur_sigma", "viewpoint_spacing", "eye_height"}) {
        FOLDVR_CHECK(layers.contains(key), std::string("the project's bake has no ") + key);
        layers.erase(key);
    }
    f.add(layers.dump());
    return f.hex();
}

DerivedResults::DerivedResults(const Project& project) : project_(project), folder_(project.derivedFolder()) {
    FOLDVR_CHECK(!project.file.empty(), "the project must be saved before it has derived results");
}

std::string DerivedResults::pathOf(const std::string& fileName) const { return (fs::path(folder_) / fileName).string(); }

void DerivedResults::ensureFolder() const {
    std::error_code ec;
    fs::create_directories(folder_, ec);
    if (ec) throw InputError(folder_, "cannot create the results folder: " + ec.message());
}

std::string DerivedResults::storedFingerprint(Stage stage) const {
    std::error_code ec;
    const std::string path = stampPath(folder_, stage);
    if (!fs::exists(path, ec)) return {};
    json stamp = json::parse(readWholeFile(path), nullptr, false);
    if (stamp.is_discarded() || !stamp.is_object() || !stamp.contains("fingerprint") || !stamp["fingerprint"].is_string()) return {};
    return stamp["fingerprint"].get<std::string>();
}

ResultStatus DerivedResults::status(Stage stage) const {
    const std::string stored = storedFingerprint(stage);
    if (stored.empty()) return ResultStatus::Missing;
    return stored == inputFingerprint(project_, stage) ? ResultStatus::Fresh : ResultStatus::Stale;
}

void DerivedResults::markFresh(Stage stage) const {
    ensureFolder();
    json stamp = {{"stage", stageName(stage)}, {"fingerprint", inputFingerprint(project_, stage)}};
    writeFileAtomically(stampPath(folder_, stage), stamp.dump(2) + "\n");
}

}  // namespace foldvr
