#pragma once
// A redirection package (docs/formats.md "Package"): everything a VR application needs to play one folded scene,
// in one file. Written by `foldvr export` (core/src/redirection/package_export.cpp), read here by the runtime.
//
// Layout, little-endian: a header (magic "FOLDVRPK", format version, section count), a table of sections (tag,
// offset, size, FNV-1a of the bytes), a checksum of header and table, then the sections:
//   MANI  the manifest: UTF-8 JSON for people and tools (version, units, space, parameters, input hashes)
//   INFO  what the runtime reads of the manifest, binary: parameters (the fog's since version 2), P's corners,
//         walking, input fingerprints
//   MESH  M: vertices (x, z), quads (4 vertex indices, counter-clockwise from +Y), interior edges, floor height
//   FOLD  M': the folded vertices and the masses (one per interior edge, in MESH's edge order)
//   TBUF  the feature buffer's top view of f (origin, texel size, size, one float per texel; -1 = no surface)
//   ATLS  the baked atlas layer f at full precision (float per texel, pages of pageSize^2)
//   AUVS  per scene triangle corner, its atlas coordinates (u, v, page)
//   HOME  per scene triangle, its home quad (the quad nearest to its centroid)
// A reader refuses a file whose magic, version, table, checksums or section contents do not check out.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "foldvr/runtime/home_choice.h"
#include "foldvr/runtime/quad_mesh.h"
#include "foldvr/runtime/redirect_vertex.h"
#include "foldvr/runtime/render_parameters.h"

namespace foldvr {

// Bumped whenever the layout or the meaning of a field changes; readers accept exactly this version.
// 2: INFO carries the fog (render.fog_distance, render.fog_grey), so engines fade what the draw radius cuts.
// 3: INFO carries which faces a pixel shows (render.occlusion_along_mesh, render.shown_faces_only).
// 4: INFO says whether faces choose their home per frame (render.homes_per_frame); HOME adds the triangles drawn
//    from a choice of homes, with those homes.
// 5: INFO says whether the package is played in the rigid view (render.rigid_view, rigid_view.h).
inline constexpr std::uint32_t kPackageFormatVersion = 5;
// Refuse larger files before reading them: a package of the largest shared scene is about 60 MB.
inline constexpr std::uint64_t kMaxPackageBytes = std::uint64_t(4) << 30;

struct PackageInfo {
    RenderParameters render;
    std::array<glm::dvec2, 4> space{};  // P's corners, counter-clockwise, metres
    double eyeHeight = kDefaultEyeHeight;             // metres above the floor
    double walkSpeed = 1.2;             // m/s, for walkthroughs
    double walkFrameRate = 30.0;        // frames per second, for walkthroughs
    // 16 hex digits each (derived_results.h): the scene file with what it references, the navigation mesh, and
    // the bake and fold inputs the results were computed from.
    std::string sceneFingerprint, navmeshFingerprint, bakeFingerprint, foldFingerprint;
};

struct Package {
    std::string manifest;  // JSON
    PackageInfo info;
    QuadMesh mesh;                            // M
    std::vector<glm::dvec2> foldedVertices;   // M', indexed like mesh's vertices
    std::vector<glm::dvec2> foldedMidpoints;  // the masses, in mesh.interiorEdges() order
    // TB with its topView (as baked); readPackage also fills density and localMax (completeFeatureBuffer).
    FeatureBuffer featureBuffer;
    int atlasPageSize = 0, atlasPageCount = 0;
    double atlasTexelsPerMetre = 0.0;
    std::vector<float> atlasF;                // pageCount * pageSize^2 texels
    std::vector<glm::vec3> cornerAtlasUv;     // 3 per scene triangle
    std::vector<std::int32_t> triangleHome;   // 1 per scene triangle: the quad nearest its centroid
    // The triangles drawn from a choice of homes (render.homesPerFrame; docs/method.md "Homes chosen per frame"),
    // ascending, and their homes: choices.copy[i] is the triangle, choices.home[i] a home (the group's first is
    // its triangleHome), choices.offMesh[i] the metres from its centroid to that home.
    HomeChoices homeChoices;
};

// The bytes of a package (throws InputError when the contents are inconsistent, e.g. mismatched counts).
std::string encodePackage(const Package& package);
// Parses and checks the bytes; `source` names them in errors. Throws InputError naming the problem.
Package decodePackage(std::string_view bytes, const std::string& source);
// Reads a package file (at most kMaxPackageBytes).
Package readPackage(const std::string& path);

// The container alone (header, table, checksums), for tools and tests that look at or rewrite single sections.
struct PackageSection {
    std::string tag;    // 4 characters
    std::string bytes;
};
std::string packSections(const std::vector<PackageSection>& sections);
// Checks the header, the table and every section's checksum; throws InputError naming the problem.
std::vector<PackageSection> unpackSections(std::string_view bytes, const std::string& source);

}  // namespace foldvr
