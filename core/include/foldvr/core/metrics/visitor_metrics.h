#pragma once
// What the visitor sees (docs/method.md "What the visitor sees"): per walkthrough frame, from the face-id buffers of
// three renders at one pose,
//   conventional  the whole scene from the virtual camera (depth only is read);
//   drawn         the faces the redirected frame draws (those within the draw radius along M), unmapped, from the
//                 virtual camera, with the fog: the conventional frame as the draw radius and fog leave it;
//   redirected    the mapped faces from the physical camera, with the fog;
// the fractions of the frame's pixels that are
//   holes    the conventional frame shows a face that is drawn, and the redirected frame shows nothing or fog
//            there while the drawn frame has not faded it to fog;
//   ghosts   the redirected frame shows a face visible nowhere in the conventional frame (another fold, geometry
//            mapped in from elsewhere), not faded to fog, not at the depth of the surface the drawn frame shows
//            there or a pixel beside it (a dense mesh's sub-pixel triangles trade places under the slightest turn),
//            and, given the scene, touching no face the conventional frame shows (a corner at the same position:
//            the same surface, whose sub-pixel triangles its samples missed; such a face is displaced, as below,
//            where it lies far from the faces it touches);
//   cut-off  the conventional frame shows a face the draw radius culls (by design: the fog hides it);
//   faded    the conventional frame shows a drawn face that the fog has faded all the way in both the drawn and
//            the redirected frame (within R, but the visitor sees fog there: what the fog costs);
//   displaced the redirected frame shows a face the conventional frame shows, but farther than kDisplacedFraction
//            of the frame's height outside the box it covers in the drawn frame: a wall thrown across the view
//            (what shown-faces-only leaves of the ghosts);
// and the grey-level SSIM of the redirected frame against `drawn` (both composited over the fog colour).
// The conventional and drawn renders may extend the redirected frame by a guard band (the same camera and focal
// length, `guard` pixels more on every side): a face they show only there lies just beyond the conventional frame's
// edge, where it is in the scene, and a turned view that shows it is the scene turned (the crab), not another fold;
// it is scored as the faces the frame shows, displaced only beyond kDisplacedFraction of the frame's height from where
// the band shows it (docs/method.md "What the visitor sees").
#include <cstdint>
#include <string>
#include <vector>

#include "foldvr/core/scene/view_source.h"

namespace foldvr {

struct Scene;

// A third of the frame's height: 30 degrees of the default 90-degree vertical view. A bend of M' legitimately moves
// what lies ahead sideways; at a sixth, the strips of a curved corridor wall that a bend moved by 15-20 degrees
// counted as thrown while the frame looked like the conventional one (spirit3 corridors' path network, one frame:
// 60 % of it, 24 % at a third), and walls thrown into the visitor's face still count at a third.
inline constexpr double kDisplacedFraction = 1.0 / 3.0;

// The guard band for a frame `height` pixels high: kDisplacedFraction of it, the distance within which a face is in
// its place; a face turned in from farther beyond the edge than that is a ghost.
int visitorGuardPixels(int height);
// The frame inside a guarded render's band.
RenderedView withoutGuard(const RenderedView& guarded, int guard);

struct VisitorFrameScore {
    double holes = 0.0, ghosts = 0.0, cutOff = 0.0, faded = 0.0, displaced = 0.0;  // fractions of the frame's pixels
    double ssim = 1.0;
};

// `sourceTriangle`: RedirectedScene::sourceTriangle (face ids are 1 + an index into it), so that the two copies of
// a face drawn on both sides of a thin wall count as one face. `fogGrey`: the fog colour empty pixels take.
// `scene`: the scene whose triangles `sourceTriangle` names, for the faces that touch (none: no face is taken for a
// neighbour of another). `guard`: the band by which `conventional` and `drawn` extend `redirected` (0: none).
VisitorFrameScore scoreVisitorFrame(const RenderedView& conventional, const RenderedView& drawn, const RenderedView& redirected,
                                    const std::vector<std::uint32_t>& sourceTriangle, double fogGrey, const Scene* scene = nullptr,
                                    int guard = 0);

// Per-pixel marks of one frame for figures: 0 nothing, 1 hole, 2 ghost, 3 cut-off, 4 faded, 5 displaced (row 0 at
// the top).
std::vector<std::uint8_t> visitorPixelMarks(const RenderedView& conventional, const RenderedView& drawn, const RenderedView& redirected,
                                            const std::vector<std::uint32_t>& sourceTriangle, double fogGrey, const Scene* scene = nullptr,
                                            int guard = 0);

// Grey-level SSIM (OpenCV quality, Wang et al. 2004) of two frames of equal size, both composited over `fogGrey`.
double frameSsim(const ImageRGBA8& a, const ImageRGBA8& b, double fogGrey);

// Median, 90th percentile and maximum over a walk (for SSIM: median, 10th percentile and minimum, the worse tail).
struct VisitorStatistic {
    double median = 0.0, p90 = 0.0, worst = 0.0;
};
struct VisitorSummary {
    size_t frames = 0;
    VisitorStatistic holes, ghosts, cutOff, faded, displaced, ssim;
    // SSIM of two conventional frames 5 cm apart (what a tiny head motion alone costs), median over the walk.
    double ssimHeadMotionMedian = 1.0;
};
VisitorSummary summariseVisitorFrames(const std::vector<VisitorFrameScore>& frames, const std::vector<double>& headMotionSsim);

// The goal a package's walk is held to (docs/method.md): holes median 0, 90th percentile under 1 %, worst frame
// under 5 %; ghosts under 1 % in every frame. Empty when met, else one line per figure missed.
std::vector<std::string> visitorGoalMisses(const VisitorSummary& summary);

}  // namespace foldvr
