// A folding (folding.h): the method names, the one serializer (folding_json.h), and fold.json read back.
#include "foldvr/core/fold/folding.h"

#include <filesystem>

#include "fold/folding_json.h"
#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/atomic_file.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {

using nlohmann::json;

const char* toString(FoldMethod method) { return method == FoldMethod::MassSpring ? "mass-spring" : "isometric"; }

FoldMethod parseFoldMethod(const std::string& name) {
    for (const FoldMethod m : {FoldMethod::MassSpring, FoldMethod::Isometric})
        if (name == toString(m)) return m;
    throw InputError("", "unknown folding method '" + name + "' (use mass-spring or isometric)");
}

FoldMethod projectFoldMethod(const FoldParameters& parameters) {
    return parameters.keepWalkingLength ? FoldMethod::Isometric : FoldMethod::MassSpring;
}

namespace {

json points(const std::vector<glm::dvec2>& p) {
    json a = json::array();
    for (const glm::dvec2& v : p) a.push_back({v.x, v.y});
    return a;
}

// `expected` [x, z] points, or InputError(path, countProblem / pointProblem).
std::vector<glm::dvec2> readPoints(const json& a, size_t expected, const std::string& path, const std::string& countProblem,
                                   const std::string& pointProblem) {
    if (!a.is_array() || a.size() != expected) throw InputError(path, countProblem);
    std::vector<glm::dvec2> out;
    for (const json& p : a) {
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) throw InputError(path, pointProblem);
        out.emplace_back(p[0].get<double>(), p[1].get<double>());
    }
    return out;
}

// A cached run's points (evaluation.h's caches).
std::vector<glm::dvec2> readPoints(const json& a, size_t expected, const std::string& path, const char* what) {
    return readPoints(a, expected, path, std::string(what) + ": expected " + std::to_string(expected) + " points (evaluate again)",
                      std::string(what) + ": a point is not [x, z]");
}

// A "method" field: a name parseFoldMethod knows, errors naming `path`.
FoldMethod methodFromJson(const json& value, const std::string& path) {
    if (!value.is_string()) throw InputError(path, "method: not a string");
    try {
        return parseFoldMethod(value.get<std::string>());
    } catch (const InputError& e) {
        throw InputError(path, e.problem());
    }
}

}  // namespace

std::vector<double> numbersFromJson(const json& a, size_t expected, const std::string& path, const char* what) {
    if (!a.is_array() || a.size() != expected)
        throw InputError(path, std::string(what) + ": expected " + std::to_string(expected) + " numbers (evaluate again)");
    std::vector<double> out;
    for (const json& v : a) {
        if (!v.is_number()) throw InputError(path, std::string(what) + ": not a number");
        out.push_back(v.get<double>());
    }
    return out;
}

json foldingJson(const Folding& d) {
    return {{"method", toString(d.method)},
            {"feature_guidance", d.featureGuidance},
            {"fitted", d.fitted},
            {"stiffness", d.stiffness},
            {"vertices", points(d.vertices)},
            {"masses", points(d.masses)},
            {"pair_angle_change_deg", d.pairAngleChange},
            {"spring_length_ratio", d.springLengthRatio},
            {"flipped_quads", d.flippedQuads},
            {"degenerate_quads", d.degenerateQuads},
            {"solver_seconds", d.solverSeconds}};
}

Folding foldingFromJson(const json& j, const NavMesh& navmesh, const MassSpringSystem& system, const std::string& path) {
    if (!j.is_object()) throw InputError(path, "a run is missing");
    Folding d;
    if (j.contains("method")) d.method = methodFromJson(j["method"], path);
    d.featureGuidance = j.value("feature_guidance", true);
    d.fitted = j.value("fitted", false);
    d.stiffness = j.value("stiffness", 0.0);
    d.vertices = readPoints(j.value("vertices", json()), navmesh.vertexCount(), path, "vertices");
    d.masses = readPoints(j.value("masses", json()), system.massCount(), path, "masses");
    d.pairAngleChange = numbersFromJson(j.value("pair_angle_change_deg", json()), system.pairs.size(), path, "pair_angle_change_deg");
    d.springLengthRatio = numbersFromJson(j.value("spring_length_ratio", json()), system.springs.size(), path, "spring_length_ratio");
    d.flippedQuads = j.value("flipped_quads", size_t(0));
    d.degenerateQuads = j.value("degenerate_quads", size_t(0));
    d.solverSeconds = j.value("solver_seconds", -1.0);
    return d;
}

namespace {

Folding loadFoldingChecked(const std::string& folder, const NavMesh& navmesh, std::vector<double>* sensitivity) {
    namespace fs = std::filesystem;
    const std::string objPath = (fs::path(folder) / "folded_navmesh.obj").string();
    const std::string jsonPath = (fs::path(folder) / "fold.json").string();
    Folding stored;
    stored.fitted = true;  // a folding is stored only when it fitted
    const nlohmann::json doc = nlohmann::json::parse(readWholeFile(jsonPath), nullptr, false);
    if (doc.is_discarded() || !doc.is_object() || doc.value("format", "") != "foldvr-fold" || !doc.contains("masses") || !doc["masses"].is_array())
        throw InputError(jsonPath, "not a FoldVR fold result");
    if (doc.contains("vertices")) {
        stored.vertices = readPoints(doc["vertices"], navmesh.vertexCount(), jsonPath,
                                     "its folded vertices do not match the project's navigation mesh (fold again)",
                                     "a folded vertex is not [x, z]");
    } else {  // results written before fold.json carried M' (format version 1 without "vertices")
        const RawPolygonMesh folded = readObj(objPath);
        if (folded.vertices.size() != navmesh.vertexCount() || folded.faces.size() != navmesh.faceCount())
            throw InputError(objPath, "does not match the project's navigation mesh (fold again)");
        for (const glm::dvec3& v : folded.vertices) stored.vertices.emplace_back(v.x, v.z);
    }
    const size_t expected = navmesh.interiorEdges().size();
    if (doc["masses"].size() != expected)
        throw InputError(jsonPath, "holds " + std::to_string(doc["masses"].size()) + " masses, the navigation mesh has " +
                                       std::to_string(expected) + " interior edges (fold again)");
    for (const auto& m : doc["masses"]) {
        const auto& p = m.value("position", nlohmann::json());
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
            throw InputError(jsonPath, "a mass has no [x, z] position");
        stored.masses.emplace_back(p[0].get<double>(), p[1].get<double>());
        const auto& s = m.value("sensitivity", nlohmann::json());
        if (!s.is_number()) throw InputError(jsonPath, "a mass has no sensitivity");
        if (sensitivity) sensitivity->push_back(s.get<double>());
    }
    stored.featureGuidance = doc.value("feature_guidance", true);
    stored.method = methodFromJson(doc.value("method", nlohmann::json("mass-spring")), jsonPath);
    return stored;
}

}  // namespace

Folding loadFolding(const std::string& folder, const NavMesh& navmesh, std::vector<double>* sensitivity) {
    const std::string jsonPath = (std::filesystem::path(folder) / "fold.json").string();
    try {
        if (sensitivity) sensitivity->clear();
        return loadFoldingChecked(folder, navmesh, sensitivity);
    } catch (const nlohmann::json::exception& e) {  // a field of another type than the format says
        throw InputError(jsonPath, std::string("not a valid fold result (") + e.what() + "): fold again");
    }
}

}  // namespace foldvr
