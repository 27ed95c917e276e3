// OBJ import/export for navigation meshes: only "v" and "f" carry data; texture, normal, group and material
// statements are skipped. Non-finite coordinates parse (validation reports them as NonFinite), malformed ones do not.
#include <charconv>
#include <filesystem>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/atomic_file.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Splits a line into whitespace-separated tokens, stopping at a '#' comment.
std::vector<std::string_view> tokenize(std::string_view line) {
    std::vector<std::string_view> tokens;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i])) ++i;
        if (i >= line.size() || line[i] == '#') break;
        size_t end = i;
        while (end < line.size() && !isSpace(line[end]) && line[end] != '#') ++end;
        tokens.push_back(line.substr(i, end - i));
        i = end;
    }
    return tokens;
}

// Quotes a token for an error message, shortened so that a garbage file cannot make a huge message.
std::string quoted(std::string_view token) {
    constexpr size_t maxShown = 32;
    std::string shown(token.substr(0, maxShown));
    for (char& c : shown)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    return "'" + shown + (token.size() > maxShown ? "...'" : "'");
}

class ObjParser {
public:
    ObjParser(const std::string& sourceName, const ObjLimits& limits) : sourceName_(sourceName), limits_(limits) {}

    RawPolygonMesh parse(std::string_view text) {
        if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte order mark
        size_t start = 0;
        while (start <= text.size()) {
            ++lineNumber_;
            size_t end = text.find('\n', start);
            if (end == std::string_view::npos) end = text.size();
            parseLine(text.substr(start, end - start));
            start = end + 1;
        }
        return std::move(mesh_);
    }

private:
    [[noreturn]] void fail(const std::string& problem) const {
        throw InputError(sourceName_, "line " + std::to_string(lineNumber_) + ": " + problem);
    }

    void parseLine(std::string_view line) {
        const std::vector<std::string_view> tokens = tokenize(line);
        if (tokens.empty()) return;
        const std::string_view keyword = tokens[0];
        if (keyword == "v") {
            parseVertex(tokens);
        } else if (keyword == "f") {
            parseFace(tokens);
        } else if (keyword == "vt" || keyword == "vn" || keyword == "vp" || keyword == "g" || keyword == "o" ||
                   keyword == "s" || keyword == "usemtl" || keyword == "mtllib" || keyword == "l" || keyword == "p") {
            // Texture coordinates, normals, groups, smoothing, materials, lines and points: not part of the floor.
        } else {
            fail("unsupported OBJ statement " + quoted(keyword));
        }
    }

    double parseCoordinate(std::string_view token) const {
        std::string_view digits = token;
        if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);  // from_chars rejects a leading '+'
        double value = 0.0;
        const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        // Out-of-range values ("1e999") are malformed too: from_chars leaves them unconverted.
        if (digits.empty() || error != std::errc() || end != digits.data() + digits.size())
            fail("malformed vertex coordinate " + quoted(token));
        return value;  // "nan" and "inf" are accepted here on purpose: validation names the vertex
    }

    void parseVertex(const std::vector<std::string_view>& tokens) {
        // "v x y z [w]" or "v x y z r g b" (vertex colours); only x, y, z matter.
        if (tokens.size() < 4) fail("a vertex needs three coordinates");
        if (mesh_.vertices.size() >= limits_.maxVertices)
            fail("more than " + std::to_string(limits_.maxVertices) + " vertices, the limit for a navigation mesh (ObjLimits::maxVertices)");
        mesh_.vertices.emplace_back(parseCoordinate(tokens[1]), parseCoordinate(tokens[2]), parseCoordinate(tokens[3]));
    }

    // "a", "a/t", "a//n" or "a/t/n": the vertex index is the part before the first '/'.
    int parseIndex(std::string_view token) const {
        const std::string_view number = token.substr(0, token.find('/'));
        std::int64_t value = 0;
        const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), value);
        if (number.empty() || error != std::errc() || end != number.data() + number.size())
            fail("malformed face index " + quoted(token));
        if (value == 0) fail("face index 0 (OBJ indices start at 1)");
        // Negative indices count back from the latest vertex; what lands outside the vertex list stays out of
        // range (negative or too large) for validation to report as BadIndex.
        const std::int64_t resolved = value > 0 ? value - 1 : static_cast<std::int64_t>(mesh_.vertices.size()) + value;
        if (resolved < std::numeric_limits<int>::min() || resolved > std::numeric_limits<int>::max())
            fail("face index " + quoted(number) + " is out of range");
        return static_cast<int>(resolved);
    }

    void parseFace(const std::vector<std::string_view>& tokens) {
        if (mesh_.faces.size() >= limits_.maxFaces)
            fail("more than " + std::to_string(limits_.maxFaces) + " faces, the limit for a navigation mesh (ObjLimits::maxFaces)");
        if (tokens.size() - 1 > kMaxFaceCorners) fail("a face with " + std::to_string(tokens.size() - 1) + " corners");
        std::vector<int> face;
        face.reserve(tokens.size() - 1);
        for (size_t i = 1; i < tokens.size(); ++i) face.push_back(parseIndex(tokens[i]));
        mesh_.faces.push_back(std::move(face));
    }

    // Navigation-mesh faces are quads; validation names other polygons, but a face of millions of corners is garbage.
    static constexpr size_t kMaxFaceCorners = 1024;
    const std::string& sourceName_;
    const ObjLimits& limits_;
    int lineNumber_ = 0;
    RawPolygonMesh mesh_;
};

void appendDouble(std::string& out, double value) {
    char buffer[64];
    // Shortest representation that reads back to the same double.
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
}

}  // namespace

RawPolygonMesh parseObj(const std::string& text, const std::string& sourceName, const ObjLimits& limits) {
    return ObjParser(sourceName, limits).parse(text);
}

RawPolygonMesh readObj(const std::string& path, const ObjLimits& limits) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > limits.maxFileBytes)
        throw InputError(path, "is " + std::to_string(size >> 20) + " MiB, above the limit of " + std::to_string(limits.maxFileBytes >> 20) +
                                   " MiB for a navigation mesh (ObjLimits::maxFileBytes)");
    return parseObj(readWholeFile(path), path, limits);
}

std::string objText(const RawPolygonMesh& mesh, const std::string& pathForErrors) {
    for (size_t f = 0; f < mesh.faces.size(); ++f)
        for (int v : mesh.faces[f])
            if (v < 0)  // OBJ cannot express it: a negative index would be read back as a relative one
                throw InputError(pathForErrors, "cannot save: face " + std::to_string(f + 1) + " refers to vertex " +
                                                    std::to_string(static_cast<long long>(v) + 1));
    std::string text;
    text.reserve(mesh.vertices.size() * 40 + mesh.faces.size() * 24);
    text += "# FoldVR navigation mesh: " + std::to_string(mesh.vertices.size()) + " vertices, " +
            std::to_string(mesh.faces.size()) + " faces\n";
    text += "# metres, Y up; faces are counter-clockwise seen from +Y\n";
    for (const glm::dvec3& v : mesh.vertices) {
        text += "v ";
        appendDouble(text, v.x);
        text += ' ';
        appendDouble(text, v.y);
        text += ' ';
        appendDouble(text, v.z);
        text += '\n';
    }
    for (const std::vector<int>& face : mesh.faces) {
        text += 'f';
        for (int v : face) {
            text += ' ';
            text += std::to_string(static_cast<long long>(v) + 1);
        }
        text += '\n';
    }
    return text;
}

void writeObj(const std::string& path, const RawPolygonMesh& mesh) { writeFileAtomically(path, objText(mesh, path)); }

}  // namespace foldvr
