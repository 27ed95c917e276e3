#pragma once
// Homes chosen per frame (docs/method.md "Homes chosen per frame"): a face piece near several parts of M is drawn
// once per nearby home (BezierMap::nearbyHomes), and each frame draws only the copy whose home is nearest the user
// along M plus off M, so the geometry around the visitor follows the part of M they stand on instead of the part
// that happens to be nearest in the plan. Runtime library (std only).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace foldvr {

// The copies among which a frame chooses: group g holds entries [start[g], start[g + 1]), the copies of one face
// piece. A piece with one home has no group: it is always drawn.
struct HomeChoices {
    std::vector<std::uint32_t> start{0};
    std::vector<std::uint32_t> copy;  // the drawn triangle (index of its first vertex / 3)
    std::vector<int> home;            // its home quad
    std::vector<float> offMesh;       // metres from the piece's centroid to that quad (0 on it)
    // Per group, how many of its first entries are the piece's fixed homes (its nearest quad, and one per side of
    // a thin wall): what the paper's homes draw (fixedHomes). Empty: one each.
    std::vector<std::uint32_t> fixed;
    size_t groups() const { return start.size() - 1; }
};

// Per group, the entry (index into copy, home and offMesh) drawn this frame: the least homeDistance[home] + offMesh,
// the first on ties. homeDistance: per quad of M, its distance along M from the user this frame (+infinity out of
// reach).
std::vector<std::uint32_t> chosenEntries(const HomeChoices& choices, const std::vector<float>& homeDistance);

// One bit per drawn triangle (bit t % 32 of word t / 32): set for every triangle outside the groups and, in each
// group, for its chosen entry's copy (chosenEntries). `triangles`: how many are drawn in all.
void chooseHomes(const HomeChoices& choices, const std::vector<float>& homeDistance, size_t triangles,
                 std::vector<std::uint32_t>& drawnBits);
// The same bits for the paper's homes: in each group its fixed entries (HomeChoices::fixed), whoever the user is.
void fixedHomes(const HomeChoices& choices, size_t triangles, std::vector<std::uint32_t>& drawnBits);

}  // namespace foldvr
