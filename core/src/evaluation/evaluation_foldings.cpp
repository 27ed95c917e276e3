// Both foldings kept for the evaluation (evaluation.h): evaluation_foldings.json.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "foldvr/core/evaluation/evaluation.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/atomic_file.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

using nlohmann::json;

FoldRunData runOf(const FoldRun& run) {
    FoldRunData d;
    d.fitted = run.report.fitted;
    d.stiffness = run.report.stiffness;
    d.vertices = run.folded.vertices;
    d.masses = run.report.positions;
    d.pairAngleChange = run.report.pairAngleChange;
    d.springLengthRatio = run.report.springLengthRatio;
    d.flippedQuads = run.folded.flippedQuads.size();
    d.degenerateQuads = run.folded.degenerateQuads.size();
    d.solverSeconds = run.solverSeconds;
    return d;
}

json points(const std::vector<glm::dvec2>& p) {
    json a = json::array();
    for (const glm::dvec2& v : p) a.push_back({v.x, v.y});
    return a;
}

json runJson(const FoldRunData& d) {
    return {{"fitted", d.fitted},
            {"stiffness", d.stiffness},
            {"vertices", points(d.vertices)},
            {"masses", points(d.masses)},
            {"pair_angle_change_deg", d.pairAngleChange},
            {"spring_length_ratio", d.springLengthRatio},
            {"flipped_quads", d.flippedQuads},
            {"degenerate_quads", d.degenerateQuads},
            {"solver_seconds", d.solverSeconds}};
}

std::vector<glm::dvec2> readPoints(const json& a, size_t expected, const std::string& path, const char* what) {
    if (!a.is_array() || a.size() != expected)
        throw InputError(path, std::string(what) + ": expected " + std::to_string(expected) + " points (evaluate again)");
    std::vector<glm::dvec2> out;
    for (const json& p : a) {
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
            throw InputError(path, std::string(what) + ": a point is not [x, z]");
        out.emplace_back(p[0].get<double>(), p[1].get<double>());
    }
    return out;
}

std::vector<double> readNumbers(const json& a, size_t expected, const std::string& path, const char* what) {
    if (!a.is_array() || a.size() != expected)
        throw InputError(path, std::string(what) + ": expected " + std::to_string(expected) + " numbers (evaluate again)");
    std::vector<double> out;
    for (const json& v : a) {
        if (!v.is_number()) throw InputError(path, std::string(what) + ": not a number");
        out.push_back(v.get<double>());
    }
    return out;
}

FoldRunData readRun(const json& j, const NavMesh& navmesh, const MassSpringSystem& system, const std::string& path) {
    if (!j.is_object()) throw InputError(path, "a run is missing");
    FoldRunData d;
    d.fitted = j.value("fitted", false);
    d.stiffness = j.value("stiffness", 0.0);
    d.vertices = readPoints(j.value("vertices", json()), navmesh.vertexCount(), path, "vertices");
    d.masses = readPoints(j.value("masses", json()), system.massCount(), path, "masses");
    d.pairAngleChange = readNumbers(j.value("pair_angle_change_deg", json()), system.pairs.size(), path, "pair_angle_change_deg");
    d.springLengthRatio = readNumbers(j.value("spring_length_ratio", json()), system.springs.size(), path, "spring_length_ratio");
    d.flippedQuads = j.value("flipped_quads", size_t(0));
    d.degenerateQuads = j.value("degenerate_quads", size_t(0));
    d.solverSeconds = j.value("solver_seconds", -1.0);
    return d;
}

}  // namespace

EvaluationFoldings foldingsOf(const FoldStageResult& result, const std::string& foldFingerprint) {
    EvaluationFoldings f;
    f.foldFingerprint = foldFingerprint;
    f.sensitivity = result.sensitivity;
    f.withGuidance = runOf(result.withGuidance);
    f.withoutGuidance = runOf(result.withoutGuidance);
    return f;
}

void saveEvaluationFoldings(const std::string& path, const EvaluationFoldings& f) {
    const json doc = {{"format", "foldvr-evaluation-foldings"},
                      {"version", 1},
                      {"fold_fingerprint", f.foldFingerprint},
                      {"sensitivity", f.sensitivity},
                      {"with_feature_guidance", runJson(f.withGuidance)},
                      {"without_feature_guidance", runJson(f.withoutGuidance)}};
    writeFileAtomically(path, doc.dump() + "\n");
}

std::optional<EvaluationFoldings> loadEvaluationFoldings(const std::string& path, const NavMesh& navmesh,
                                                         const MassSpringSystem& system) {
    if (!std::filesystem::exists(path)) return std::nullopt;
    const json doc = json::parse(readWholeFile(path), nullptr, false);
    try {
        if (doc.is_discarded() || !doc.is_object() || doc.value("format", "") != "foldvr-evaluation-foldings")
            throw InputError(path, "not a FoldVR evaluation foldings file");
        EvaluationFoldings f;
        f.foldFingerprint = doc.value("fold_fingerprint", "");
        f.sensitivity = readNumbers(doc.value("sensitivity", json()), system.massCount(), path, "sensitivity");
        f.withGuidance = readRun(doc.value("with_feature_guidance", json()), navmesh, system, path);
        f.withoutGuidance = readRun(doc.value("without_feature_guidance", json()), navmesh, system, path);
        return f;
    } catch (const json::exception& e) {  // a field of another type than the format says
        throw InputError(path, std::string("not a valid evaluation foldings file (") + e.what() + ")");
    }
}

}  // namespace foldvr
