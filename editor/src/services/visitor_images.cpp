// The visitor's frames (visitor_images.h).
#include "services/visitor_images.h"

#include <algorithm>
#include <cmath>

#include "foldvr/core/metrics/visitor_metrics.h"

namespace foldvr::services {

ImageRGBA8 overFog(const ImageRGBA8& image, double fogGrey) {
    ImageRGBA8 out = image;
    const double fog = std::clamp(fogGrey, 0.0, 1.0) * 255.0;
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            std::uint8_t* p = out.at(x, y);
            const double a = p[3] / 255.0;
            for (int c = 0; c < 3; ++c) p[c] = std::uint8_t(std::lround(a * p[c] + (1.0 - a) * fog));
            p[3] = 255;
        }
    return out;
}

ImageRGBA8 visitorMarksImage(const RedirectionSession& session, const RedirectionSession::VisitorFrames& views) {
    const double fogGrey = session.settings().render.fogGrey;
    // The redirected frame, dimmed, with holes in red, ghosts in magenta, cut-off (culled by design) in blue, faded
    // (drawn, but all fog) in amber and displaced (a shown face thrown across the view) in cyan.
    ImageRGBA8 out = overFog(views.redirected.colour, fogGrey);
    const std::vector<std::uint8_t> marks = visitorPixelMarks(views.guardedConventional, views.guardedDrawn, views.redirected,
                                                                session.redirectedScene().sourceTriangle, fogGrey, &session.scene(), views.guard);
    static const std::uint8_t colours[6][3] = {{0, 0, 0}, {255, 30, 30}, {255, 0, 255}, {60, 110, 255}, {230, 170, 40}, {0, 220, 220}};
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            std::uint8_t* p = out.at(x, y);
            const std::uint8_t m = marks[size_t(y) * size_t(out.width) + size_t(x)];
            for (int c = 0; c < 3; ++c) p[c] = m == 0 ? std::uint8_t(p[c] / 2) : colours[m][c];
        }
    return out;
}

}  // namespace foldvr::services
