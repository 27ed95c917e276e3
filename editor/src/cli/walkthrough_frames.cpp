#include "cli/walkthrough_frames.h"

#include <cstdio>
#include <filesystem>

#include "cli/progress_bar.h"
#include "foldvr/atomic_file.h"
#include "foldvr/errors.h"
#include "foldvr/walkthrough.h"

namespace foldvr::cli {

void writeWalkthrough(const RedirectionSession& session, const std::string& out, size_t frameCount, int width, int height) {
    const auto frames = walkPath(session.navmesh(), session.map(), coveringPath(session.navmesh()), session.settings().walk.speed,
                                 session.settings().walk.frameRate);
    if (frames.empty()) throw InputError(session.settings().source, "the walkthrough path is empty");
    std::filesystem::create_directories(out);
    std::string csv = "frame,time_s,virtual_x,virtual_z,virtual_yaw_deg,physical_x,physical_z,physical_yaw_deg,quad\n";
    for (size_t i = 0; i < frames.size(); ++i) {
        const WalkFrame& f = frames[i];
        char line[256];
        std::snprintf(line, sizeof line, "%zu,%.4f,%.5f,%.5f,%.3f,%.5f,%.5f,%.3f,%d\n", i, f.time, f.virtualPosition.x, f.virtualPosition.y,
                      f.virtualYawDegrees, f.physicalPosition.x, f.physicalPosition.y, f.physicalYawDegrees, f.quad);
        csv += line;
    }
    writeFileAtomically(out + "/walk.csv", csv);
    const size_t count = std::min(frames.size(), frameCount);
    ProgressBar progress("frames");
    for (size_t k = 0; k < count; ++k) {
        const size_t i = count == 1 ? 0 : k * (frames.size() - 1) / (count - 1);
        const WalkFrame& f = frames[i];
        const RenderedFrame conventional = session.conventional(f.virtualPosition, f.virtualYawDegrees, width, height);
        const RenderedFrame refined = session.redirected(f.physicalPosition, f.physicalYawDegrees, f.quad, f.virtualPosition, true, width, height);
        const RenderedFrame global = session.redirected(f.physicalPosition, f.physicalYawDegrees, f.quad, f.virtualPosition, false, width, height);
        const ImageRGBA8 tops = session.topViews(f.virtualPosition, f.physicalPosition, height);
        char name[64];
        std::snprintf(name, sizeof name, "/frame_%04zu.png", k);
        writePng(out + name, sideBySide({&conventional.colour, &refined.colour, &global.colour, &tops}));
        progress.update(k + 1, count);
    }
    progress.finish();
    std::printf("walked %zu frames (%.1f s, %.1f m); wrote %zu of them and walk.csv to %s/\n", frames.size(), frames.back().time,
                frames.back().time * session.settings().walk.speed, count, out.c_str());
}

}  // namespace foldvr::cli
