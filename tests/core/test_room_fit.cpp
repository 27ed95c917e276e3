// What to expect before folding: the uniform-shrink gain, the mean width, floors told from paths.
#include <gtest/gtest.h>

#include <cmath>

#include "foldvr/core/navmesh/navmesh_autogen.h"
#include "foldvr/core/project/room_fit.h"

namespace foldvr {
namespace {

TEST(RoomFit, AFloorOfFourTimesTheRoomShrinksByTwo) {
    PhysicalSpace room;  // 4 x 4 m
    // A 8 x 8 m floor: 64 m^2 of M, 32 m of outline, mean width 4 m.
    const RoomFit fit = estimateRoomFit(64.0, 32.0, room, EvaluationParameters{});
    EXPECT_DOUBLE_EQ(fit.uniformShrinkGain, 2.0);
    EXPECT_DOUBLE_EQ(fit.meanWidth, 4.0);
    EXPECT_TRUE(fit.shrinks);
    EXPECT_NE(describeRoomFit(fit, EvaluationParameters{}).find("--paths"), std::string::npos);
}

TEST(RoomFit, PathsOfTheSameAreaAreNotAFloor) {
    PhysicalSpace room;
    // 64 m^2 as a 1.5 m wide strip: 42.7 m long, outline 2 x (42.7 + 1.5).
    const double length = 64.0 / 1.5;
    const RoomFit fit = estimateRoomFit(64.0, 2.0 * (length + 1.5), room, EvaluationParameters{});
    EXPECT_DOUBLE_EQ(fit.uniformShrinkGain, 2.0);
    EXPECT_NEAR(fit.meanWidth, 1.5, 0.06);
    EXPECT_FALSE(fit.shrinks);
}

TEST(RoomFit, TheWidestPathForTurnsKeepsBothEdgesInsideTheThresholds) {
    PhysicalSpace room;
    room.width = 6.0;  // the shorter side (4 m) bounds the U-turn
    const EvaluationParameters t;
    const RoomFit fit = estimateRoomFit(10.0, 20.0, room, t);
    const double w = fit.widestPathForTurns, r = (4.0 - w) / 2.0;
    EXPECT_GT(w, 0.0);
    // At that width one edge sits on its threshold and the other inside.
    const double inner = r / (r - w / 2), outer = r / (r + w / 2);
    EXPECT_LE(inner, t.gainHigh + 1e-12);
    EXPECT_GE(outer, t.gainLow - 1e-12);
    EXPECT_TRUE(std::abs(inner - t.gainHigh) < 1e-9 || std::abs(outer - t.gainLow) < 1e-9);
}

TEST(RoomFit, AMeshThatFitsNeedsNoHint) {
    PhysicalSpace room;
    const RoomFit fit = estimateRoomFit(9.0, 12.0, room, EvaluationParameters{});
    EXPECT_FALSE(fit.shrinks);
    EXPECT_LT(fit.uniformShrinkGain, 1.0);
    EXPECT_NE(describeRoomFit(fit, EvaluationParameters{}).find("fits P"), std::string::npos);
}

TEST(RoomFit, AnEditedMeshIsMeasuredFromItsFaces) {
    // A 3 x 1 strip of unit quads: area 3, outline 8, mean width 0.75.
    RawPolygonMesh strip;
    for (int i = 0; i <= 3; ++i) strip.vertices.push_back({double(i), 0.0, 0.0}), strip.vertices.push_back({double(i), 0.0, 1.0});
    for (int i = 0; i < 3; ++i) strip.faces.push_back({2 * i, 2 * i + 1, 2 * i + 3, 2 * i + 2});
    const RoomFit fit = estimateRoomFit(strip, PhysicalSpace{}, EvaluationParameters{});
    EXPECT_DOUBLE_EQ(fit.navmeshArea, 3.0);
    EXPECT_DOUBLE_EQ(fit.meanWidth, 0.75);
}

TEST(RoomFit, PathsOfQuadsTooLongForTheRoomsTurnsGetAHint) {
    // A 1.5 m wide strip, 20 m long, of quads `edge` long: two across for 0.75 m, four across for 0.375 m.
    const auto strip = [](double edge) {
        RawPolygonMesh m;
        const int across = int(std::lround(1.5 / edge)), along = int(std::lround(20.0 / edge));
        for (int i = 0; i <= along; ++i)
            for (int j = 0; j <= across; ++j) m.vertices.push_back({i * edge, 0.0, j * edge});
        for (int i = 0; i < along; ++i)
            for (int j = 0; j < across; ++j) {
                const int a = i * (across + 1) + j;
                m.faces.push_back({a, a + 1, a + across + 2, a + across + 1});
            }
        return m;
    };
    const EvaluationParameters t;
    const RoomFit coarse = estimateRoomFit(strip(0.75), PhysicalSpace{}, t), fine = estimateRoomFit(strip(0.375), PhysicalSpace{}, t);
    EXPECT_DOUBLE_EQ(coarse.medianQuadEdge, 0.75);
    EXPECT_DOUBLE_EQ(fine.medianQuadEdge, 0.375);
    // A validated mesh gives the same figures as the mesh being edited.
    EXPECT_DOUBLE_EQ(estimateRoomFit(NavMesh::fromRaw(strip(0.75), "strip"), PhysicalSpace{}, t).medianQuadEdge, 0.75);
    // The strip's mean width (1.40 m: 2 area / outline) in 4 m: its tightest turn has its middle at 1.30 m, a quarter
    // turn of 2.05 m spans four 0.51 m quads.
    EXPECT_DOUBLE_EQ(coarse.longestQuadForTurns, pathQuadLengthLimit(coarse.meanWidth, 4.0));
    EXPECT_NEAR(coarse.longestQuadForTurns, 0.51, 0.01);
    EXPECT_NE(describeRoomFit(coarse, t).find("long for this room's turns"), std::string::npos) << describeRoomFit(coarse, t);
    EXPECT_EQ(describeRoomFit(fine, t).find("long for this room's turns"), std::string::npos) << describeRoomFit(fine, t);
    PhysicalSpace large;
    large.width = large.depth = 12.0;  // turns at 5.25 m: 0.75 m quads are short enough, and the strip fits anyway
    EXPECT_EQ(describeRoomFit(estimateRoomFit(strip(0.75), large, t), t).find("long for this room's turns"), std::string::npos);
}

}  // namespace
}  // namespace foldvr
