// The package container and its sections: a round trip keeps every value; truncated, corrupted, wrong-version and
// inconsistent packages are refused with a message naming the problem.
#include <cmath>
#include <cstring>
#include <functional>

#include <gtest/gtest.h>

#include "foldvr/runtime/binary_io.h"
#include "foldvr/runtime/errors.h"
#include "foldvr/runtime/package.h"
#include "runtime/package_builders.h"

namespace foldvr {
namespace {

using test::rigidPackage;
using test::RigidMotion;

std::string messageOf(std::string_view bytes) {
    try {
        decodePackage(bytes, "pkg");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(PackageFormat, RoundTripKeepsEveryValue) {
    Package in = rigidPackage(4, 3, {0.3, {1.0, -2.0}});
    // Triangle 1 (home quad 1) may also be drawn from quads 7 and 9.
    in.homeChoices.copy = {1, 1, 1};
    in.homeChoices.home = {1, 7, 9};
    in.homeChoices.offMesh = {0.0f, 1.5f, 2.25f};
    in.homeChoices.start = {0, 3};
    const Package out = decodePackage(encodePackage(in), "pkg");
    EXPECT_EQ(out.manifest, in.manifest);
    EXPECT_EQ(out.info.sceneFingerprint, in.info.sceneFingerprint);
    EXPECT_EQ(out.info.foldFingerprint, in.info.foldFingerprint);
    EXPECT_EQ(out.info.render.sMax, in.info.render.sMax);
    EXPECT_EQ(out.info.space[2], in.info.space[2]);
    EXPECT_EQ(out.mesh.vertices(), in.mesh.vertices());
    EXPECT_EQ(out.mesh.quads(), in.mesh.quads());
    ASSERT_EQ(out.mesh.interiorEdges().size(), in.mesh.interiorEdges().size());
    EXPECT_EQ(out.mesh.interiorEdges()[5].face1, in.mesh.interiorEdges()[5].face1);
    EXPECT_EQ(out.foldedVertices, in.foldedVertices);  // bit for bit: doubles are stored as they are
    EXPECT_EQ(out.foldedMidpoints, in.foldedMidpoints);
    EXPECT_EQ(out.featureBuffer.topView, in.featureBuffer.topView);
    EXPECT_EQ(out.featureBuffer.width, in.featureBuffer.width);
    EXPECT_EQ(out.atlasF, in.atlasF);
    EXPECT_EQ(out.cornerAtlasUv, in.cornerAtlasUv);
    EXPECT_EQ(out.triangleHome, in.triangleHome);
    EXPECT_EQ(out.homeChoices.start, in.homeChoices.start);
    EXPECT_EQ(out.homeChoices.copy, in.homeChoices.copy);
    EXPECT_EQ(out.homeChoices.home, in.homeChoices.home);
    EXPECT_EQ(out.homeChoices.offMesh, in.homeChoices.offMesh);
    // The reader completes TB: density from f = x / 4 clamped to [rMin, rMax] = [0.1, 0.6].
    const FeatureBuffer& tb = out.featureBuffer;
    ASSERT_EQ(tb.density.size(), tb.topView.size());
    EXPECT_FLOAT_EQ(tb.density[tb.texelAt({0.05, 1.0})], 0.0f);  // f = 0.0125 < rMin
    EXPECT_NEAR(tb.density[tb.texelAt({1.45, 1.0})], (1.45 / 4 - 0.1) / 0.5, 1e-6);
    EXPECT_FLOAT_EQ(tb.density[tb.texelAt({4.5, 1.0})], 1.0f);
    // p_max lies to the right (f grows with x) within half the 1 m window.
    const glm::vec2 pMax = tb.localMax[tb.texelAt({1.45, 1.0})];
    EXPECT_NEAR(pMax.x, 1.95, 1e-5);
}

TEST(PackageFormat, HomeChoicesThatContradictTheTrianglesAreRefused) {
    const auto refused = [](const HomeChoices& choices, const std::string& message) {
        Package p = rigidPackage(4, 3, {});
        p.homeChoices = choices;
        try {
            decodePackage(encodePackage(p), "pkg");
            ADD_FAILURE() << "accepted: " << message;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
        }
    };
    refused({{0, 2}, {1, 1}, {3, 7}, {0.0f, 1.0f}}, "names the wrong triangle or home");  // triangle 1's home is quad 1
    refused({{0, 1}, {1}, {1}, {0.0f}}, "fewer than two homes");
    refused({{0, 2}, {1, 1}, {1, 70}, {0.0f, 1.0f}}, "out of range");                  // 12 quads
    refused({{0, 2}, {1, 1}, {1, 7}, {0.0f, -1.0f}}, "out of range");
    refused({{0, 2, 4}, {2, 2, 1, 1}, {2, 7, 1, 7}, {0.0f, 1.0f, 0.0f, 1.0f}}, "names the wrong triangle or home");  // not ascending
}

TEST(PackageFormat, EveryTruncationIsRefused) {
    const std::string bytes = encodePackage(rigidPackage(3, 2, {}));
    for (size_t n = 0; n < bytes.size(); ++n) {
        const std::string message = messageOf(std::string_view(bytes).substr(0, n));
        ASSERT_FALSE(message.empty()) << "a package cut to " << n << " of " << bytes.size() << " bytes was accepted";
        ASSERT_EQ(message.rfind("pkg: ", 0), 0u) << message;  // names the file
    }
}

TEST(PackageFormat, EveryFlippedByteIsRefused) {
    const std::string bytes = encodePackage(rigidPackage(3, 2, {}));
    for (size_t i = 0; i < bytes.size(); ++i) {
        std::string damaged = bytes;
        damaged[i] = char(damaged[i] ^ 0x5a);
        ASSERT_FALSE(messageOf(damaged).empty()) << "byte " << i << " flipped was accepted";
    }
}

TEST(PackageFormat, OtherVersionsAreRefusedByName) {
    std::string bytes = encodePackage(rigidPackage(3, 2, {}));
    const std::uint32_t next = kPackageFormatVersion + 1;
    std::memcpy(bytes.data() + 8, &next, 4);
    EXPECT_NE(messageOf(bytes).find("package format version " + std::to_string(next) + " is not supported"), std::string::npos)
        << messageOf(bytes);
    EXPECT_NE(messageOf("not a package at all").find("not a FoldVR package"), std::string::npos);
}

TEST(PackageFormat, OlderPackagesAreRefusedWithTheFix) {
    // Version 1 had no fog in INFO (an engine would draw the cut-off edge unfaded), version 2 no visibility flags,
    // version 4 no rigid view (an engine would draw a rigid-view package mapped).
    for (const std::uint32_t old : {1u, 2u, 4u}) {
        std::string bytes = encodePackage(rigidPackage(3, 2, {}));
        std::memcpy(bytes.data() + 8, &old, 4);
        const std::string message = messageOf(bytes);
        EXPECT_EQ(message.rfind("pkg: ", 0), 0u) << message;
        EXPECT_NE(message.find("package format version " + std::to_string(old) + " is not supported"), std::string::npos) << message;
        EXPECT_NE(message.find("foldvr export PROJECT --out PACKAGE --update"), std::string::npos) << message;
    }
}

TEST(PackageFormat, TheFogTravelsWithThePackage) {
    Package in = rigidPackage(3, 2, {});
    in.info.render.fogDistance = 3.25;
    in.info.render.fogGrey = 0.3;
    const Package out = decodePackage(encodePackage(in), "pkg");
    EXPECT_EQ(out.info.render.fogDistance, 3.25);
    EXPECT_EQ(out.info.render.fogGrey, 0.3);
}

TEST(PackageFormat, WhichFacesAPixelShowsTravelsWithThePackage) {
    for (const bool occlusion : {false, true})
        for (const bool shown : {false, true}) {
            Package in = rigidPackage(3, 2, {});
            in.info.render.occlusionAlongMesh = occlusion;
            in.info.render.shownFacesOnly = shown;
            const Package out = decodePackage(encodePackage(in), "pkg");
            EXPECT_EQ(out.info.render.occlusionAlongMesh, occlusion);
            EXPECT_EQ(out.info.render.shownFacesOnly, shown);
        }
}

TEST(PackageFormat, TheRigidViewTravelsWithThePackage) {
    for (const bool rigid : {false, true}) {
        Package in = rigidPackage(3, 2, {});
        in.info.render.rigidView = rigid;
        in.info.render.homesPerFrame = true;  // its own bit, beside the rigid view's
        const Package out = decodePackage(encodePackage(in), "pkg");
        EXPECT_EQ(out.info.render.rigidView, rigid);
        EXPECT_TRUE(out.info.render.homesPerFrame);
    }
}

// Sections rewritten with valid checksums: the contents themselves are checked.
std::string withSection(const Package& p, const std::string& tag, const std::function<void(std::string&)>& edit) {
    std::vector<PackageSection> sections = unpackSections(encodePackage(p), "pkg");
    for (PackageSection& s : sections)
        if (s.tag == tag) edit(s.bytes);
    return packSections(sections);
}

TEST(PackageFormat, InconsistentSectionsAreRefused) {
    const Package p = rigidPackage(3, 2, {});
    auto expectRefused = [&](const std::string& tag, const std::function<void(std::string&)>& edit, const std::string& expected) {
        const std::string message = messageOf(withSection(p, tag, edit));
        EXPECT_NE(message.find(expected), std::string::npos) << tag << ": " << message;
    };
    auto setU32 = [](size_t at, std::uint32_t v) { return [=](std::string& b) { std::memcpy(b.data() + at, &v, 4); }; };
    // A vertex count far beyond the section: refused before anything is allocated.
    expectRefused("MESH", setU32(0, 0x7fffffff), "declares 2147483647 entries");
    // A quad refers to a vertex that does not exist (MESH: 3 counts, floor, 12 vertices of 16 bytes, then quads).
    expectRefused("MESH", setU32(3 * 4 + 8 + 12 * 16, 999), "refers to vertex 1000");
    // A vertex at NaN.
    expectRefused("MESH", [](std::string& b) { const double nan = std::nan(""); std::memcpy(b.data() + 20, &nan, 8); }, "not finite");
    // A folding of another mesh.
    expectRefused("FOLD", setU32(0, 11), "the folding has 11 vertices");
    // A feature buffer of 2^15 x 2^15 texels declared in a few hundred bytes.
    expectRefused("TBUF", setU32(24, 1u << 15), "declares");
    expectRefused("TBUF", setU32(24, 0), "feature buffer's grid");
    // A home quad out of range.
    expectRefused("HOME", setU32(4, 6), "home quad is out of range");
    // rMax below rMin (INFO starts with rMin, rMax as doubles).
    expectRefused("INFO", [](std::string& b) { const double v = 0.05; std::memcpy(b.data() + 8, &v, 8); }, "out of its range");
    // Visibility flags no reader knows (INFO: 8 doubles, refinement, 2 doubles, then the flags).
    expectRefused("INFO", setU32(8 * 8 + 4 + 2 * 8, 16), "unknown visibility flags 16");
    // A section missing altogether.
    std::vector<PackageSection> sections = unpackSections(encodePackage(p), "pkg");
    sections.erase(sections.begin() + 3);
    EXPECT_NE(messageOf(packSections(sections)).find("no FOLD section"), std::string::npos);
    // Trailing bytes in a section (another layout).
    expectRefused("HOME", [](std::string& b) { b += "xx"; }, "unexpected bytes");
}

TEST(PackageFormat, ReadPackageNamesMissingFiles) {
    try {
        readPackage("/nonexistent/folder/x.fvrpkg");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/folder/x.fvrpkg"), std::string::npos);
    }
}

}  // namespace
}  // namespace foldvr
