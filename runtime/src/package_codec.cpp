// Package bytes <-> Package (package.h has the layout). Every count and offset read from the file is checked before
// it is used, so a truncated, corrupted or hostile package is an InputError naming the problem.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "foldvr/runtime/binary_io.h"
#include "foldvr/runtime/package.h"

namespace foldvr {
namespace {

constexpr char kMagic[8] = {'F', 'O', 'L', 'D', 'V', 'R', 'P', 'K'};
constexpr size_t kHeaderBytes = 8 + 4 + 4;
constexpr size_t kEntryBytes = 4 + 4 + 8 + 8 + 8;
constexpr std::uint32_t kMaxSections = 64;
constexpr const char* kSectionOrder[] = {"MANI", "INFO", "MESH", "FOLD", "TBUF", "ATLS", "AUVS", "HOME"};
// Sizes beyond which a section is refused as corrupt rather than allocated: far above any real scene (the shared
// scenes have 3 200 quads, 500 k triangles and 4 atlas pages of 4096^2), far below what would exhaust memory.
constexpr std::uint32_t kMaxFeatureBufferSide = 1 << 15;  // texels
constexpr std::uint64_t kMaxFeatureBufferTexels = std::uint64_t(1) << 28;
constexpr std::uint32_t kMaxAtlasPageSize = 1 << 14;
constexpr std::uint32_t kMaxAtlasPages = 256;
constexpr double kMaxCoordinate = 1e6;  // metres
constexpr std::uint32_t kMaxStringBytes = 1 << 10;

void putString(ByteWriter& w, const std::string& s) {
    w.put(std::uint32_t(s.size()));
    w.putBytes(s);
}
std::string getString(ByteReader& r, const char* what) {
    const auto n = r.get<std::uint32_t>();
    if (n > kMaxStringBytes) throw InputError(r.source(), std::string("corrupt: ") + what + " is " + std::to_string(n) + " bytes long");
    return std::string(r.getBytes(n, what));
}

bool finite(glm::dvec2 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate; }

std::string encodeInfo(const PackageInfo& info) {
    ByteWriter w;
    const RenderParameters& r = info.render;
    for (double v : {r.rMin, r.rMax, r.sMax, r.epsilon, r.localMaxWindow, r.featureBufferTexelsPerMetre, r.geodesicRadius,
                     r.fieldOfViewDegrees})
        w.put(v);
    w.put(std::uint32_t(r.refinement ? 1 : 0));
    w.put(r.fogDistance);
    w.put(r.fogGrey);
    w.put(std::uint32_t((r.occlusionAlongMesh ? 1u : 0u) | (r.shownFacesOnly ? 2u : 0u) | (r.homesPerFrame ? 4u : 0u) | (r.rigidView ? 8u : 0u)));
    for (const glm::dvec2& c : info.space) w.put(c);
    w.put(info.eyeHeight);
    w.put(info.walkSpeed);
    w.put(info.walkFrameRate);
    for (const std::string* s : {&info.sceneFingerprint, &info.navmeshFingerprint, &info.bakeFingerprint, &info.foldFingerprint})
        putString(w, *s);
    return w.take();
}

PackageInfo decodeInfo(ByteReader r) {
    PackageInfo info;
    RenderParameters& p = info.render;
    for (double* v : {&p.rMin, &p.rMax, &p.sMax, &p.epsilon, &p.localMaxWindow, &p.featureBufferTexelsPerMetre, &p.geodesicRadius,
                      &p.fieldOfViewDegrees})
        *v = r.get<double>();
    p.refinement = r.get<std::uint32_t>() != 0;
    p.fogDistance = r.get<double>();
    p.fogGrey = r.get<double>();
    const auto visibility = r.get<std::uint32_t>();
    if (visibility > 15u) throw InputError(r.source(), "corrupt: unknown visibility flags " + std::to_string(visibility));
    p.occlusionAlongMesh = (visibility & 1u) != 0;
    p.shownFacesOnly = (visibility & 2u) != 0;
    p.homesPerFrame = (visibility & 4u) != 0;
    p.rigidView = (visibility & 8u) != 0;
    for (glm::dvec2& c : info.space) c = r.get<glm::dvec2>();
    info.eyeHeight = r.get<double>();
    info.walkSpeed = r.get<double>();
    info.walkFrameRate = r.get<double>();
    for (std::string* s : {&info.sceneFingerprint, &info.navmeshFingerprint, &info.bakeFingerprint, &info.foldFingerprint})
        *s = getString(r, "a fingerprint");
    r.expectEnd();
    // The same limits as the project file's (core parameter_fields.h), which export checked: anything else is corrupt.
    auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
    if (!(in(p.rMin, 0, 10) && in(p.rMax, 0, 10) && p.rMax > p.rMin && in(p.sMax, 1, 10) && in(p.epsilon, 0.001, 1) &&
          in(p.localMaxWindow, 0.05, 10) && in(p.featureBufferTexelsPerMetre, 1, 200) && in(p.geodesicRadius, 0.5, 1000) &&
          in(p.fieldOfViewDegrees, 10, 170) && in(p.fogDistance, 0, 100) && in(p.fogGrey, 0, 1) && in(info.eyeHeight, 0.1, 3) && in(info.walkSpeed, 0.1, 10) && in(info.walkFrameRate, 1, 240)))
        throw InputError(r.source(), "corrupt: a rendering or walking parameter is out of its range");
    for (const glm::dvec2& c : info.space)
        if (!finite(c)) throw InputError(r.source(), "corrupt: a corner of the physical space is not finite");
    return info;
}

std::string encodeMesh(const QuadMesh& mesh) {
    ByteWriter w;
    w.put(std::uint32_t(mesh.vertexCount()));
    w.put(std::uint32_t(mesh.quadCount()));
    w.put(std::uint32_t(mesh.interiorEdges().size()));
    w.put(mesh.floorHeight());
    w.putArray(mesh.vertices());
    w.putArray(mesh.quads());
    w.putArray(mesh.interiorEdges());
    return w.take();
}

// Strictly convex and counter-clockwise seen from +Y, with an area: what NavMesh validated before export, and
// what the Bezier map's inverse bilinear step and its quad-size grid rely on. Seen from +Y with x to the right, z
// points down the page, so counter-clockwise turns have z x - x z > 0 in (x, z) coordinates.
bool wellShaped(const std::array<glm::dvec2, 4>& c) {
    double area2 = 0.0;
    for (int k = 0; k < 4; ++k) {
        const glm::dvec2 a = c[size_t(k)], b = c[size_t((k + 1) % 4)], d = c[size_t((k + 2) % 4)];
        const glm::dvec2 e0 = b - a, e1 = d - b;
        if (e0.y * e1.x - e0.x * e1.y <= 0.0) return false;
        area2 += a.y * b.x - a.x * b.y;
    }
    return area2 > 1e-12;
}

QuadMesh decodeMesh(ByteReader r) {
    const auto vertexCount = r.get<std::uint32_t>(), quadCount = r.get<std::uint32_t>(), edgeCount = r.get<std::uint32_t>();
    const auto floor = r.get<double>();
    auto vertices = r.getArray<glm::dvec2>(vertexCount, "the navigation-mesh vertices");
    auto quads = r.getArray<std::array<int, 4>>(quadCount, "the navigation-mesh quads");
    auto edges = r.getArray<InteriorEdge>(edgeCount, "the interior edges");
    r.expectEnd();
    for (const glm::dvec2& v : vertices)
        if (!finite(v)) throw InputError(r.source(), "corrupt: a navigation-mesh vertex is not finite or beyond 10^6 m");
    if (!std::isfinite(floor) || std::abs(floor) > kMaxCoordinate) throw InputError(r.source(), "corrupt: the floor height");
    QuadMesh mesh(std::move(vertices), std::move(quads), std::move(edges), floor, r.source());
    for (size_t f = 0; f < mesh.quadCount(); ++f)
        if (!wellShaped(mesh.corners(int(f))))
            throw InputError(r.source(), "corrupt: quad " + std::to_string(f + 1) + " is not strictly convex and counter-clockwise");
    // Every shared edge must be listed: count each quad edge's uses.
    std::map<std::pair<int, int>, int> uses;
    for (const auto& q : mesh.quads())
        for (int k = 0; k < 4; ++k) ++uses[std::minmax(q[size_t(k)], q[size_t((k + 1) % 4)])];
    size_t shared = 0;
    for (const auto& [edge, n] : uses) {
        if (n > 2) throw InputError(r.source(), "corrupt: an edge is shared by more than two quads");
        shared += n == 2;
    }
    if (shared != mesh.interiorEdges().size()) throw InputError(r.source(), "corrupt: the interior edges do not match the quads");
    return mesh;
}

std::string encodeFold(const Package& p) {
    ByteWriter w;
    w.put(std::uint32_t(p.foldedVertices.size()));
    w.put(std::uint32_t(p.foldedMidpoints.size()));
    w.putArray(p.foldedVertices);
    w.putArray(p.foldedMidpoints);
    return w.take();
}

void decodeFold(ByteReader r, Package& p) {
    const auto vertices = r.get<std::uint32_t>(), masses = r.get<std::uint32_t>();
    if (vertices != p.mesh.vertexCount() || masses != p.mesh.interiorEdges().size())
        throw InputError(r.source(), "corrupt: the folding has " + std::to_string(vertices) + " vertices and " + std::to_string(masses) +
                                         " masses for a mesh of " + std::to_string(p.mesh.vertexCount()) + " and " +
                                         std::to_string(p.mesh.interiorEdges().size()));
    p.foldedVertices = r.getArray<glm::dvec2>(vertices, "the folded vertices");
    p.foldedMidpoints = r.getArray<glm::dvec2>(masses, "the masses");
    r.expectEnd();
    for (const auto* points : {&p.foldedVertices, &p.foldedMidpoints})
        for (const glm::dvec2& v : *points)
            if (!finite(v)) throw InputError(r.source(), "corrupt: a folded position is not finite or beyond 10^6 m");
}

std::string encodeFeatureBuffer(const FeatureBuffer& tb) {
    ByteWriter w;
    w.put(tb.origin);
    w.put(tb.texelSize);
    w.put(std::uint32_t(tb.width));
    w.put(std::uint32_t(tb.height));
    w.putArray(tb.topView);
    return w.take();
}

FeatureBuffer decodeFeatureBuffer(ByteReader r, const PackageInfo& info) {
    FeatureBuffer tb;
    tb.origin = r.get<glm::dvec2>();
    tb.texelSize = r.get<double>();
    const auto width = r.get<std::uint32_t>(), height = r.get<std::uint32_t>();
    if (!finite(tb.origin) || !(tb.texelSize >= 1.0 / 200.0 && tb.texelSize <= 1.0) || width == 0 || height == 0 ||
        width > kMaxFeatureBufferSide || height > kMaxFeatureBufferSide || std::uint64_t(width) * height > kMaxFeatureBufferTexels)
        throw InputError(r.source(), "corrupt: the feature buffer's grid (" + std::to_string(width) + " x " + std::to_string(height) + ")");
    tb.width = int(width);
    tb.height = int(height);
    tb.topView = r.getArray<float>(std::uint64_t(width) * height, "the feature buffer");
    r.expectEnd();
    for (const float f : tb.topView)
        if (!std::isfinite(f)) throw InputError(r.source(), "corrupt: a feature-buffer texel is not finite");
    completeFeatureBuffer(tb, info.render);
    return tb;
}

std::string encodeAtlas(const Package& p) {
    ByteWriter w;
    w.put(std::uint32_t(p.atlasPageSize));
    w.put(std::uint32_t(p.atlasPageCount));
    w.put(p.atlasTexelsPerMetre);
    w.putArray(p.atlasF);
    return w.take();
}

void decodeAtlas(ByteReader r, Package& p) {
    const auto size = r.get<std::uint32_t>(), pages = r.get<std::uint32_t>();
    p.atlasTexelsPerMetre = r.get<double>();
    if (size > kMaxAtlasPageSize || pages > kMaxAtlasPages || (size == 0) != (pages == 0) || !std::isfinite(p.atlasTexelsPerMetre))
        throw InputError(r.source(), "corrupt: the atlas has " + std::to_string(pages) + " pages of " + std::to_string(size) + " texels");
    p.atlasPageSize = int(size);
    p.atlasPageCount = int(pages);
    p.atlasF = r.getArray<float>(std::uint64_t(size) * size * pages, "the atlas");
    r.expectEnd();
}

std::string encodeTriangles(const Package& p) {
    ByteWriter w;
    w.put(std::uint32_t(p.triangleHome.size()));
    w.putArray(p.cornerAtlasUv);
    return w.take();
}

std::string encodeHomes(const Package& p) {
    ByteWriter w;
    w.put(std::uint32_t(p.triangleHome.size()));
    w.putArray(p.triangleHome);
    const HomeChoices& c = p.homeChoices;
    w.put(std::uint32_t(c.groups()));
    w.putArray(c.start);
    w.putArray(c.copy);
    w.putArray(c.home);
    w.putArray(c.offMesh);
    return w.take();
}

// The choices' shape: groups of two homes or more, of ascending distinct triangles, the first home the
// triangle's nearest, every home a quad, every distance finite and not negative.
void checkHomeChoices(const HomeChoices& c, const Package& p, const std::string& source) {
    if (c.start.empty() || c.start.front() != 0 || c.start.back() != c.copy.size() || c.home.size() != c.copy.size() ||
        c.offMesh.size() != c.copy.size())
        throw InputError(source, "corrupt: the home choices do not add up");
    for (size_t g = 0; g < c.groups(); ++g) {
        const std::uint32_t begin = c.start[g], end = c.start[g + 1];
        if (end < begin + 2 || end > c.copy.size()) throw InputError(source, "corrupt: a home choice has fewer than two homes");
        const std::uint32_t t = c.copy[begin];
        if (t >= p.triangleHome.size() || (g > 0 && c.copy[c.start[g - 1]] >= t) || c.home[begin] != p.triangleHome[t])
            throw InputError(source, "corrupt: a home choice names the wrong triangle or home");
        for (std::uint32_t i = begin; i < end; ++i)
            if (c.copy[i] != t || c.home[i] < 0 || size_t(c.home[i]) >= p.mesh.quadCount() || !std::isfinite(c.offMesh[i]) ||
                c.offMesh[i] < 0.0f)
                throw InputError(source, "corrupt: a home choice is out of range");
    }
}

void decodeTriangles(ByteReader uvs, ByteReader homes, Package& p) {
    const auto n = uvs.get<std::uint32_t>();
    p.cornerAtlasUv = uvs.getArray<glm::vec3>(std::uint64_t(n) * 3, "the atlas coordinates");
    uvs.expectEnd();
    const auto m = homes.get<std::uint32_t>();
    if (m != n) throw InputError(homes.source(), "corrupt: " + std::to_string(m) + " home quads for " + std::to_string(n) + " triangles");
    p.triangleHome = homes.getArray<std::int32_t>(m, "the home quads");
    for (const std::int32_t h : p.triangleHome)
        if (h < 0 || size_t(h) >= p.mesh.quadCount()) throw InputError(homes.source(), "corrupt: a home quad is out of range");
    HomeChoices& c = p.homeChoices;
    const auto groups = homes.get<std::uint32_t>();
    c.start = homes.getArray<std::uint32_t>(std::uint64_t(groups) + 1, "the home choices");
    const std::uint64_t entries = c.start.back();
    c.copy = homes.getArray<std::uint32_t>(entries, "the home choices");
    c.home = homes.getArray<std::int32_t>(entries, "the home choices");
    c.offMesh = homes.getArray<float>(entries, "the home choices");
    homes.expectEnd();
    checkHomeChoices(c, p, homes.source());
}

}  // namespace

std::string encodePackage(const Package& p) {
    if (p.cornerAtlasUv.size() != 3 * p.triangleHome.size())
        throw InputError("", "package: " + std::to_string(p.cornerAtlasUv.size()) + " atlas coordinates for " +
                                 std::to_string(p.triangleHome.size()) + " triangles");
    if (p.atlasF.size() != size_t(p.atlasPageCount) * size_t(p.atlasPageSize) * size_t(p.atlasPageSize))
        throw InputError("", "package: the atlas layer does not match its page size and count");
    if (p.featureBuffer.topView.size() != size_t(p.featureBuffer.width) * size_t(p.featureBuffer.height))
        throw InputError("", "package: the feature buffer has no top view of f");
    const std::string payloads[] = {p.manifest,          encodeInfo(p.info), encodeMesh(p.mesh),   encodeFold(p),
                                    encodeFeatureBuffer(p.featureBuffer), encodeAtlas(p), encodeTriangles(p), encodeHomes(p)};
    std::vector<PackageSection> sections;
    for (size_t i = 0; i < std::size(payloads); ++i) sections.push_back({kSectionOrder[i], payloads[i]});
    return packSections(sections);
}

std::string packSections(const std::vector<PackageSection>& sections) {
    const std::uint32_t count = std::uint32_t(sections.size());
    ByteWriter head;
    head.putBytes(std::string_view(kMagic, 8));
    head.put(kPackageFormatVersion);
    head.put(count);
    std::uint64_t offset = kHeaderBytes + count * kEntryBytes + 8;
    for (const PackageSection& s : sections) {
        FOLDVR_CHECK(s.tag.size() == 4, "a package section tag has 4 characters");
        head.putBytes(s.tag);
        head.put(std::uint32_t(0));
        head.put(offset);
        head.put(std::uint64_t(s.bytes.size()));
        head.put(fnv1a64(s.bytes.data(), s.bytes.size()));
        offset += s.bytes.size();
    }
    std::string out = head.take();
    const std::uint64_t headChecksum = fnv1a64(out.data(), out.size());
    out.append(reinterpret_cast<const char*>(&headChecksum), 8);
    for (const PackageSection& s : sections) out += s.bytes;
    return out;
}

std::vector<PackageSection> unpackSections(std::string_view bytes, const std::string& source) {
    ByteReader head(bytes, source);
    if (bytes.size() < 8 || std::memcmp(bytes.data(), kMagic, 8) != 0)
        throw InputError(source, "not a FoldVR package (no FOLDVRPK header)");
    head.getBytes(8, "the header");
    const auto version = head.get<std::uint32_t>();
    if (version != kPackageFormatVersion)
        throw InputError(source, "package format version " + std::to_string(version) + " is not supported (this FoldVR reads version " +
                                     std::to_string(kPackageFormatVersion) + "); export it again with this FoldVR: "
                                     "foldvr export PROJECT --out PACKAGE --update");
    const auto count = head.get<std::uint32_t>();
    if (count == 0 || count > kMaxSections) throw InputError(source, "corrupt: " + std::to_string(count) + " sections");
    struct Entry {
        std::string tag;
        std::uint64_t offset, size, checksum;
    };
    std::vector<Entry> table;
    for (std::uint32_t i = 0; i < count; ++i) {
        std::string tag(head.getBytes(4, "the section table"));
        head.get<std::uint32_t>();
        const auto offset = head.get<std::uint64_t>(), size = head.get<std::uint64_t>(), checksum = head.get<std::uint64_t>();
        table.push_back({std::move(tag), offset, size, checksum});
    }
    const size_t headBytes = head.position();
    if (head.get<std::uint64_t>() != fnv1a64(bytes.data(), headBytes))
        throw InputError(source, "corrupt: the header's checksum does not match (the file was damaged or cut short)");
    std::vector<PackageSection> sections;
    for (const Entry& e : table) {
        if (e.offset > bytes.size() || e.size > bytes.size() - e.offset)
            throw InputError(source, "truncated: section " + e.tag + " runs past the end of the file (" + std::to_string(bytes.size()) +
                                         " bytes)");
        const std::string_view data = bytes.substr(size_t(e.offset), size_t(e.size));
        if (fnv1a64(data.data(), data.size()) != e.checksum)
            throw InputError(source, "corrupt: section " + e.tag + "'s checksum does not match");
        sections.push_back({e.tag, std::string(data)});
    }
    return sections;
}

Package decodePackage(std::string_view bytes, const std::string& source) {
    const std::vector<PackageSection> sections = unpackSections(bytes, source);
    auto section = [&](const char* tag) {
        const PackageSection* found = nullptr;
        for (const PackageSection& s : sections)
            if (s.tag == tag) {
                if (found) throw InputError(source, std::string("corrupt: section ") + tag + " appears twice");
                found = &s;
            }
        if (!found) throw InputError(source, std::string("corrupt: no ") + tag + " section");
        return ByteReader(found->bytes, source + " (" + tag + ")");
    };
    Package p;
    {
        ByteReader manifest = section("MANI");
        p.manifest = std::string(manifest.getBytes(manifest.remaining(), "the manifest"));
    }
    p.info = decodeInfo(section("INFO"));
    p.mesh = decodeMesh(section("MESH"));
    decodeFold(section("FOLD"), p);
    p.featureBuffer = decodeFeatureBuffer(section("TBUF"), p.info);
    decodeAtlas(section("ATLS"), p);
    decodeTriangles(section("AUVS"), section("HOME"), p);
    return p;
}

Package readPackage(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError(path, "cannot open: is a folder");
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) throw InputError(path, "cannot open: " + ec.message());
    if (size > kMaxPackageBytes)
        throw InputError(path, "is " + std::to_string(size >> 20) + " MiB, more than a package may be (" +
                                   std::to_string(kMaxPackageBytes >> 20) + " MiB)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot open");
    std::string bytes(size_t(size), '\0');
    in.read(bytes.data(), std::streamsize(size));
    if (in.gcount() != std::streamsize(size)) throw InputError(path, "read failed");
    return decodePackage(bytes, path);
}

}  // namespace foldvr
