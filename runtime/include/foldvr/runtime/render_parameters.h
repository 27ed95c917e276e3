#pragma once
// Step 3's tunables (parameters.h lists every stage's; this group lives in the runtime because a package carries
// it and the runtime's vertex program reads it). Each field states its default, unit and limits.

namespace foldvr {

// The visitor's eye height above the floor where nothing else says it (metres): a standing adult's. The bake's
// viewpoints, the generators' head room, the package and the sessions all start from it.
inline constexpr double kDefaultEyeHeight = 1.6;

// Step 3: detail-preserving redirected rendering (Alg. 3).
struct RenderParameters {
    double rMin = 0.1;                // feature intensity mapped to 0 [0, 10]
    double rMax = 0.6;                // feature intensity mapped to 1 (> rMin) [0, 10]
    double sMax = 1.5;                // maximum scaling factor of Eq. 6 [1, 10]
    double epsilon = 0.05;            // metres from p_max to q [0.001, 1]
    double localMaxWindow = 1.0;      // metres, side of the square window for the local maximum of f [0.05, 10]
    double featureBufferTexelsPerMetre = 20.0;  // TB resolution [1, 200]
    double geodesicRadius = 8.0;      // metres along M within which faces are drawn [0.5, 1000]
    bool refinement = true;           // the local detail-preserving step on top of the global Bezier map
    double fieldOfViewDegrees = 90.0; // vertical field of view of rendered frames [10, 170]
    // The designed cut-off (docs/method.md "Draw radius and fog"): a face fades to the fog colour over the last
    // fogDistance metres along M before geodesicRadius, so what the radius cuts has already faded. 0 turns it off.
    double fogDistance = 2.0;         // metres [0, 100]
    double fogGrey = 0.55;            // grey level of the fog colour [0, 1]
    // Which faces a redirected pixel shows (docs/method.md "Which faces a pixel shows"). Off, both:
    // the paper's frame (depth in P, every face within the radius drawn).
    bool occlusionAlongMesh = true;   // depth = the farther of eye distance and distance along M (+ off M)
    bool shownFacesOnly = true;       // draw only the scene triangles the conventional (virtual-eye) frame shows
    // A face near several parts of M is drawn, each frame, from the one nearest the user along M plus off M (docs/
    // method.md "Homes chosen per frame"). Off: from its nearest quad in the plan, as the paper. Path-network
    // projects turn it on (project_create.cpp); on whole floors it changed no frame and tripled the faces drawn.
    bool homesPerFrame = false;
    // The rigid view (docs/method.md "The rigid view", rigid_view.h): the scene drawn as it is from the tracked
    // virtual pose, turned by the folding's rotation around the user, instead of mapped into P. The radius, fog and
    // the three settings above then do not apply: nothing is mapped, so no other fold can show.
    bool rigidView = true;
};

}  // namespace foldvr
