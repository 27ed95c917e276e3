#pragma once
// Which way the visitor walks in the scene (docs/method.md "The rigid view", walking direction): their virtual
// motion, averaged with weights that fall off exponentially with the distance walked in the room since. The rigid
// view turns the view so that this direction keeps its folded heading (RigidView::viewYawDegrees). Virtual, because
// the folded paths turn in the room where they run straight in the scene, and a memory lags only where its
// direction turns ("Remembered in the scene"). By distance, not time, so that standing still keeps the last
// direction and the same walk gives the same views at any frame rate.
// Runtime library (glm and std only).
#include <glm/vec2.hpp>

namespace foldvr {

class WalkingDirection {
public:
    // Metres: half a step. The folding turns a path by 35-50 degrees per metre walked (the path networks' middle
    // walks), so a longer memory lags the direction the visitor walks now: with one step (0.75 m) the crab's median
    // fell by a third instead of a half (docs/method.md "The rigid view"). The head's sway from side to side (2-3 cm
    // per step) turns a direction this short by about 3 degrees, 6 with the lag correction below (test); the view
    // moves by the folding's shear's share of that (the two rotations differ by the shear), a degree or two.
    static constexpr double kMemoryMetres = 0.3;
    // Metres: a second, shorter memory. Where the walk turns steadily (the folded paths turn 40-120 degrees per
    // physical metre), a memory of length L lags the direction walked now by about the turn per metre times L: 23
    // degrees for 0.3 m at 80 deg/m. The two memories lag by L and l, so their difference measures the lag, and
    // weighted() turns the long memory on by L / (L - l) times it (docs/method.md "The rigid view").
    static constexpr double kShortMemoryMetres = 0.1;
    // Degrees: the correction fades linearly, as the two memories' difference grows to this, to the short memory's
    // own direction. So much difference means a sharp turn (a corner, a dead end's turn back), which a steady turn
    // does not describe: carried on at full strength there, the correction overshot (the view's largest change
    // between two frames 4 cm apart 23-35 degrees instead of 11-14); the long memory alone lagged a corner by its
    // whole length, and the short one, the most recent steps, lags least (docs/method.md "Sharp turns").
    static constexpr double kSharpTurnDegrees = 45.0;
    // Metres: motion is counted once it adds up to this much. A tracked head that stands still still jitters (a
    // fraction of a millimetre per frame), and counted step by step, that jitter would walk the memory away within
    // seconds and turn the view back toward Procrustes' rotation; one frame of walking (1.2 m/s at 30 Hz: 4 cm)
    // is more than this, so a walk is counted frame by frame as before.
    static constexpr double kCountedMetres = 0.02;
    // Metres: a step longer than this between two updates (15 m/s at 30 Hz) is no walk but a jump (tracking lost
    // and found, a recentred play area): the direction starts again instead of pointing along the jump.
    static constexpr double kJumpMetres = 0.5;

    // The visitor moved by `virtualStep` in the scene and `physicalStep` in the room (top view, metres) since the
    // last update: the direction is the virtual one, the distances (weights, counting, jumps) the physical ones.
    void moved(glm::dvec2 virtualStep, glm::dvec2 physicalStep);
    // The visitor faces `virtualHeading` (their head's heading pulled back into the scene). Only where the memory
    // is empty (never walked, or started again after a jump): it then starts along that heading, as if they had
    // walked half the memory that way, so a visitor who walks where they look sees the scene come straight toward
    // them from the first step (docs/method.md "Remembered in the scene"). Called every frame, it changes nothing
    // once they have walked, so the head's turns still reach the view one for one while they stand.
    void faced(glm::dvec2 virtualHeading);
    void reset() { sum_ = axisSum_ = shortSum_ = pending_ = pendingPhysical_ = glm::dvec2(0.0); }
    // The walking direction, as long as the sum of the steps each weighted by exp(-(metres walked since) /
    // kMemoryMetres) (kMemoryMetres long after a long straight walk, shorter over the first metres, 0 before any),
    // along that sum turned by the lag correction above. Where the visitor turned back by more than 120 degrees,
    // the line they walk along instead (axis() below), pointing the way of the sum.
    glm::dvec2 weighted() const;
    // How much the direction is to be trusted, 0 (never walked) to 1 (walked half the memory or more in one
    // direction, or back and forth along one line).
    double confidence() const;

private:
    // The line walked along: the sum of the steps at twice their angle (a step and its reverse add up), weighted as
    // sum_, and its unit direction at half that angle. The rigid view's rotation from v to A v is the same for -v,
    // so a visitor who turns back at a dead end walks the same line: the sum of their steps passes through 0 there
    // (the view fell back to Procrustes' rotation for a few centimetres), the line's sum does not. Past a turn of
    // 120 degrees the line's sum is the longer of the two and lies between the two lines walked, where the sum of
    // the steps swings through the directions across them (docs/method.md "Turning back").
    glm::dvec2 axis() const;
    glm::dvec2 sum_{0.0};
    glm::dvec2 axisSum_{0.0};
    glm::dvec2 shortSum_{0.0};  // the same with kShortMemoryMetres
    glm::dvec2 pending_{0.0};          // virtual motion since the last counted step
    glm::dvec2 pendingPhysical_{0.0};  // physical motion since then, under kCountedMetres
};

}  // namespace foldvr
