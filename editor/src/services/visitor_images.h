#pragma once
// The frames a designer looks at for what the visitor sees (docs/method.md "What the visitor sees"): the fog colour
// where nothing is drawn, and the redirected frame with its holes, ghosts, cut-off and faded pixels marked. Shared by
// `foldvr walk` / `play` and the editor's preview.
#include <cstdint>
#include <vector>

#include "services/redirection_session.h"

namespace foldvr::services {

// Empty pixels painted the fog colour, alpha 1: what a headset shows where nothing is drawn.
ImageRGBA8 overFog(const ImageRGBA8& image, double fogGrey);
// The redirected frame with its holes (red), ghosts (magenta) and cut-off pixels (blue) marked, as `session` scores
// them (RedirectionSession::scoreVisitor).
ImageRGBA8 visitorMarksImage(const RedirectionSession& session, const RedirectionSession::VisitorFrames& views);
}  // namespace foldvr::services
