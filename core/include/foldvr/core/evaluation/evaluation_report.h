#pragma once
// report.html of `foldvr evaluate` (docs/evaluation.md): the metric tables of one evaluation with and without
// feature guidance, and PNG figures beside the page (relative <img> sources). Self-contained: nothing outside the
// output folder is referenced, no scripts, no network.
#include <string>
#include <vector>

#include "foldvr/core/evaluation/evaluation.h"

namespace foldvr {

struct ReportFigure {
    std::string file;     // PNG file name relative to the report (no "..", no absolute path)
    std::string title;    // e.g. "Fig. 6: angle change per spring"
    std::string caption;  // what the reader sees
};

std::string evaluationReportHtml(const EvaluationResult& result, const std::vector<ReportFigure>& figures);

// The src attribute of every <img> tag of `html`, in order (for checks that each resolves to a PNG).
std::vector<std::string> reportImageSources(const std::string& html);

}  // namespace foldvr
