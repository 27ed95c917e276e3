// chooseHomes (runtime/include/foldvr/runtime/home_choice.h): per group of copies of a face piece, the copy whose
// home is nearest the user along M plus off M is drawn; faces outside the groups always are.
#include <gtest/gtest.h>

#include <limits>

#include "foldvr/runtime/home_choice.h"

namespace foldvr {
namespace {

bool drawn(const std::vector<std::uint32_t>& bits, std::uint32_t t) { return (bits[t / 32] >> (t % 32)) & 1u; }

TEST(HomeChoice, TheCopyNearestAlongMPlusOffMIsDrawnAndTheOthersAreNot) {
    HomeChoices choices;
    // Piece A: triangles 3 (home 0, 2 m off) and 40 (home 1, on it). Piece B: triangles 5 (home 2) and 7 (home 0).
    for (const auto& [copy, home, off] : {std::tuple{3u, 0, 2.0f}, std::tuple{40u, 1, 0.0f}}) {
        choices.copy.push_back(copy), choices.home.push_back(home), choices.offMesh.push_back(off);
    }
    choices.start.push_back(2);
    for (const auto& [copy, home, off] : {std::tuple{5u, 2, 0.5f}, std::tuple{7u, 0, 0.5f}}) {
        choices.copy.push_back(copy), choices.home.push_back(home), choices.offMesh.push_back(off);
    }
    choices.start.push_back(4);
    const float far = std::numeric_limits<float>::infinity();
    std::vector<std::uint32_t> bits;
    // The user on home 0: A from home 0 (0 + 2 < 3 + 0), B from home 0 (0.5 < 1.5).
    chooseHomes(choices, {0.0f, 3.0f, 1.0f}, 41, bits);
    ASSERT_EQ(bits.size(), 2u);
    EXPECT_TRUE(drawn(bits, 3) && !drawn(bits, 40));
    EXPECT_TRUE(drawn(bits, 7) && !drawn(bits, 5));
    for (std::uint32_t t : {0u, 1u, 2u, 4u, 6u, 8u, 31u, 32u, 39u}) EXPECT_TRUE(drawn(bits, t)) << t;
    // The user on home 1, home 0 out of reach: A from home 1, B from home 2.
    chooseHomes(choices, {far, 0.0f, 4.0f}, 41, bits);
    EXPECT_TRUE(!drawn(bits, 3) && drawn(bits, 40));
    EXPECT_TRUE(drawn(bits, 5) && !drawn(bits, 7));
    // A tie: the group's first copy.
    chooseHomes(choices, {1.0f, 3.0f, 1.0f}, 41, bits);
    EXPECT_TRUE(drawn(bits, 3) && !drawn(bits, 40));
    EXPECT_TRUE(drawn(bits, 5) && !drawn(bits, 7));
}

TEST(HomeChoice, ThePapersHomesDrawEachGroupsFixedEntriesWhereverTheUserIs) {
    HomeChoices choices;
    // Piece A: triangles 2 and 9 are its fixed homes (both sides of a thin wall), 4 a nearby one; piece B: 6 fixed,
    // 8 nearby.
    choices.copy = {2, 9, 4, 6, 8};
    choices.home = {0, 1, 2, 3, 4};
    choices.offMesh = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
    choices.start = {0, 3, 5};
    choices.fixed = {2, 1};
    std::vector<std::uint32_t> bits;
    fixedHomes(choices, 10, bits);
    for (std::uint32_t t = 0; t < 10; ++t) EXPECT_EQ(drawn(bits, t), t != 4 && t != 8) << t;
    // Without fixed counts, the first entry of each group.
    choices.fixed.clear();
    fixedHomes(choices, 10, bits);
    for (std::uint32_t t = 0; t < 10; ++t) EXPECT_EQ(drawn(bits, t), t != 9 && t != 4 && t != 8) << t;
}

TEST(HomeChoice, WithoutGroupsEveryTriangleIsDrawn) {
    std::vector<std::uint32_t> bits;
    chooseHomes(HomeChoices{}, {}, 70, bits);
    ASSERT_EQ(bits.size(), 3u);
    for (std::uint32_t t = 0; t < 70; ++t) EXPECT_TRUE(drawn(bits, t));
}

}  // namespace
}  // namespace foldvr
