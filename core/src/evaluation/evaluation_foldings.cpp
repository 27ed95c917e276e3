// Both foldings kept for the evaluation (evaluation.h): evaluation_foldings.json.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "fold/folding_json.h"
#include "foldvr/core/evaluation/evaluation.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/fold/mass_spring.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/atomic_file.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
using nlohmann::json;

EvaluationFoldings foldingsOf(const FoldStageResult& result, const std::string& foldFingerprint) {
    EvaluationFoldings f;
    f.foldFingerprint = foldFingerprint;
    f.sensitivity = result.sensitivity;
    f.withGuidance = foldingOf(result, true);
    f.withoutGuidance = foldingOf(result, false);
    return f;
}

void saveEvaluationFoldings(const std::string& path, const EvaluationFoldings& f) {
    const json doc = {{"format", "foldvr-evaluation-foldings"},
                      {"version", 1},
                      {"fold_fingerprint", f.foldFingerprint},
                      {"sensitivity", f.sensitivity},
                      {"with_feature_guidance", foldingJson(f.withGuidance)},
                      {"without_feature_guidance", foldingJson(f.withoutGuidance)}};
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
        f.sensitivity = numbersFromJson(doc.value("sensitivity", json()), system.massCount(), path, "sensitivity");
        f.withGuidance = foldingFromJson(doc.value("with_feature_guidance", json()), navmesh, system, path);
        f.withoutGuidance = foldingFromJson(doc.value("without_feature_guidance", json()), navmesh, system, path);
        return f;
    } catch (const json::exception& e) {  // a field of another type than the format says
        throw InputError(path, std::string("not a valid evaluation foldings file (") + e.what() + ")");
    }
}

}  // namespace foldvr
