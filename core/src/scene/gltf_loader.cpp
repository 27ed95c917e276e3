// glTF 2.0 import. tinygltf parses the JSON/GLB container and decodes images; everything it hands over that comes
// from the file (accessor ranges, indices, node graph, numbers) is checked here before use.
#include "foldvr/core/scene/gltf_loader.h"

#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <string_view>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include "foldvr/core/project/atomic_file.h"
#include "foldvr/core/project/context.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

constexpr int kMaxNodeDepth = 1024;  // deeper graphs are treated as hostile (recursion guard)

class GltfReader {
public:
    GltfReader(const std::string& path, const tinygltf::Model& model, Context& context, const GltfLoadOptions& options)
        : path_(path), model_(model), context_(context), options_(options) {}

    Scene read() {
        scene_.sourcePath = path_;
        readMaterials();
        std::vector<int> roots;
        if (model_.defaultScene >= 0 && model_.defaultScene < int(model_.scenes.size()))
            roots = model_.scenes[model_.defaultScene].nodes;
        else if (!model_.scenes.empty())
            roots = model_.scenes[0].nodes;
        else
            roots = rootNodes();
        std::vector<char> onPath(model_.nodes.size(), 0);
        for (int root : roots) visitNode(root, glm::dmat4(1.0), 0, onPath);
        if (skippedModes_ > 0)
            context_.warn(path_ + ": skipped " + std::to_string(skippedModes_) + " primitive(s) that are not triangles (points or lines)");
        return std::move(scene_);
    }

private:
    [[noreturn]] void fail(const std::string& problem) const { throw InputError(path_, problem); }

    std::vector<int> rootNodes() const {
        std::vector<char> isChild(model_.nodes.size(), 0);
        for (const auto& n : model_.nodes)
            for (int c : n.children)
                if (c >= 0 && c < int(isChild.size())) isChild[c] = 1;
        std::vector<int> roots;
        for (int i = 0; i < int(model_.nodes.size()); ++i)
            if (!isChild[i]) roots.push_back(i);
        return roots;
    }

    void readMaterials() {
        for (size_t i = 0; i < model_.images.size(); ++i) scene_.images.push_back(convertImage(int(i)));
        for (const auto& m : model_.materials) {
            SceneMaterial out;
            out.name = m.name;
            const auto& pbr = m.pbrMetallicRoughness;
            if (pbr.baseColorFactor.size() == 4)
                out.baseColorFactor = glm::vec4(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                                                float(pbr.baseColorFactor[2]), float(pbr.baseColorFactor[3]));
            if (!std::isfinite(out.baseColorFactor.x + out.baseColorFactor.y + out.baseColorFactor.z + out.baseColorFactor.w))
                fail("material '" + m.name + "' has a non-finite base colour factor");
            const int texture = pbr.baseColorTexture.index;
            if (texture >= 0) {
                if (texture >= int(model_.textures.size())) fail("material '" + m.name + "' refers to missing texture " + std::to_string(texture));
                const int source = model_.textures[texture].source;
                if (source < 0 || source >= int(model_.images.size()))
                    context_.warn(path_ + ": texture " + std::to_string(texture) + " has no image; material '" + m.name + "' uses its base colour");
                else if (!options_.loadImages)
                    out.baseColorTexture = source;  // pixels not decoded on purpose; keep the reference
                else if (scene_.images[source].rgba.empty())
                    context_.warn(path_ + ": image '" + scene_.images[source].name + "' could not be loaded; material '" + m.name + "' uses its base colour");
                else
                    out.baseColorTexture = source;
                if (pbr.baseColorTexture.texCoord != 0)
                    context_.warn(path_ + ": material '" + m.name + "' uses TEXCOORD_" + std::to_string(pbr.baseColorTexture.texCoord) + "; TEXCOORD_0 is used instead");
            }
            out.alphaMode = m.alphaMode == "MASK" ? AlphaMode::Mask : m.alphaMode == "BLEND" ? AlphaMode::Blend : AlphaMode::Opaque;
            out.alphaCutoff = float(m.alphaCutoff);
            out.doubleSided = m.doubleSided;
            scene_.materials.push_back(out);
        }
    }

    SceneImage convertImage(int index) const {
        const tinygltf::Image& img = model_.images[index];
        SceneImage out;
        out.name = !img.uri.empty() && img.uri.rfind("data:", 0) != 0 ? img.uri : img.name.empty() ? "image " + std::to_string(index) : img.name;
        if (!options_.loadImages || img.image.empty() || img.width <= 0 || img.height <= 0) return out;
        const int channels = img.component;
        const int bytesPerChannel = img.bits == 16 ? 2 : 1;
        const size_t expected = size_t(img.width) * size_t(img.height) * size_t(channels) * size_t(bytesPerChannel);
        if (channels < 1 || channels > 4 || img.image.size() < expected) return out;  // treated as undecodable
        out.width = img.width;
        out.height = img.height;
        out.rgba.resize(size_t(img.width) * size_t(img.height) * 4);
        for (size_t p = 0; p < size_t(img.width) * size_t(img.height); ++p) {
            std::uint8_t v[4] = {0, 0, 0, 255};
            for (int c = 0; c < channels; ++c) {
                // 16-bit data is little endian; its high byte is the 8-bit value.
                const size_t at = (p * channels + c) * bytesPerChannel + (bytesPerChannel - 1);
                v[c] = img.image[at];
            }
            if (channels == 1) v[1] = v[2] = v[0];
            if (channels == 2) { v[3] = v[1]; v[1] = v[2] = v[0]; }
            std::memcpy(&out.rgba[p * 4], v, 4);
        }
        if (std::max(out.width, out.height) > options_.maxTextureSide) downscale(out);
        return out;
    }

    // Scales an image down so that its longer side is maxTextureSide (OpenCV's area filter averages the texels
    // each new texel covers: no aliasing), with a warning naming it.
    void downscale(SceneImage& image) const {
        const double scale = double(options_.maxTextureSide) / std::max(image.width, image.height);
        const int width = std::max(1, int(std::lround(image.width * scale))), height = std::max(1, int(std::lround(image.height * scale)));
        const cv::Mat in(image.height, image.width, CV_8UC4, image.rgba.data());
        cv::Mat out;
        cv::resize(in, out, cv::Size(width, height), 0, 0, cv::INTER_AREA);
        context_.warn(path_ + ": image '" + image.name + "' is " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                      ", scaled down to " + std::to_string(width) + " x " + std::to_string(height) + " (GltfLoadOptions::maxTextureSide)");
        image.width = width;
        image.height = height;
        image.rgba.assign(out.data, out.data + size_t(width) * size_t(height) * 4);
    }

    glm::dmat4 localTransform(const tinygltf::Node& node, int index) const {
        if (node.matrix.size() == 16) {
            glm::dmat4 m = glm::make_mat4(node.matrix.data());
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r)
                    if (!std::isfinite(m[c][r])) fail("node " + std::to_string(index) + " has a non-finite matrix");
            return m;
        }
        glm::dmat4 t(1.0), r(1.0), s(1.0);
        if (node.translation.size() == 3) t = glm::translate(glm::dmat4(1.0), glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
        if (node.rotation.size() == 4) r = glm::mat4_cast(glm::normalize(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2])));
        if (node.scale.size() == 3) s = glm::scale(glm::dmat4(1.0), glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
        glm::dmat4 m = t * r * s;
        for (int c = 0; c < 4; ++c)
            for (int rr = 0; rr < 4; ++rr)
                if (!std::isfinite(m[c][rr])) fail("node " + std::to_string(index) + " has a non-finite transform");
        return m;
    }

    void visitNode(int index, const glm::dmat4& parent, int depth, std::vector<char>& onPath) {
        if (index < 0 || index >= int(model_.nodes.size())) fail("refers to missing node " + std::to_string(index));
        if (onPath[index]) fail("the node graph has a cycle through node " + std::to_string(index));
        if (depth > kMaxNodeDepth) fail("the node graph is deeper than " + std::to_string(kMaxNodeDepth) + " levels");
        onPath[index] = 1;
        const tinygltf::Node& node = model_.nodes[index];
        const glm::dmat4 world = parent * localTransform(node, index);
        if (node.mesh >= 0) {
            if (node.mesh >= int(model_.meshes.size())) fail("node " + std::to_string(index) + " refers to missing mesh " + std::to_string(node.mesh));
            const tinygltf::Mesh& mesh = model_.meshes[node.mesh];
            for (size_t p = 0; p < mesh.primitives.size(); ++p) addPrimitive(mesh, int(p), world);
        }
        for (int child : node.children) visitNode(child, world, depth + 1, onPath);
        onPath[index] = 0;
    }

    // A checked view of one accessor: element i of component c as a double.
    struct AccessorView {
        const unsigned char* base = nullptr;
        size_t count = 0, stride = 0;
        int componentType = 0, components = 0;
        bool normalized = false;
        double get(size_t i, int c) const {
            const unsigned char* at = base + i * stride;
            switch (componentType) {
                case TINYGLTF_COMPONENT_TYPE_FLOAT: { float v; std::memcpy(&v, at + 4 * c, 4); return v; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: { double v = at[c]; return normalized ? v / 255.0 : v; }
                case TINYGLTF_COMPONENT_TYPE_BYTE: { double v = double(std::int8_t(at[c])); return normalized ? std::max(v / 127.0, -1.0) : v; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t v; std::memcpy(&v, at + 2 * c, 2); return normalized ? v / 65535.0 : v; }
                case TINYGLTF_COMPONENT_TYPE_SHORT: { std::int16_t v; std::memcpy(&v, at + 2 * c, 2); return normalized ? std::max(v / 32767.0, -1.0) : v; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t v; std::memcpy(&v, at + 4 * c, 4); return v; }
            }
            return 0.0;
        }
    };

    AccessorView view(int accessorIndex, const std::string& what) const {
        const std::string name = "accessor " + std::to_string(accessorIndex) + " (" + what + ")";
        if (accessorIndex < 0 || accessorIndex >= int(model_.accessors.size())) fail(what + " refers to missing accessor " + std::to_string(accessorIndex));
        const tinygltf::Accessor& a = model_.accessors[accessorIndex];
        if (a.sparse.isSparse) fail(name + " is sparse, which FoldVR does not support");
        if (a.bufferView < 0 || a.bufferView >= int(model_.bufferViews.size())) fail(name + " has no valid buffer view");
        const tinygltf::BufferView& bv = model_.bufferViews[a.bufferView];
        if (bv.buffer < 0 || bv.buffer >= int(model_.buffers.size())) fail(name + ": buffer view refers to a missing buffer");
        const tinygltf::Buffer& buffer = model_.buffers[bv.buffer];
        const int componentSize = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
        const int components = tinygltf::GetNumComponentsInType(uint32_t(a.type));
        if (componentSize <= 0 || components <= 0) fail(name + " has an unknown component or element type");
        const size_t elementSize = size_t(componentSize) * size_t(components);
        const size_t stride = bv.byteStride ? bv.byteStride : elementSize;
        if (stride < elementSize) fail(name + " has a byte stride smaller than its element");
        if (bv.byteOffset > buffer.data.size() || bv.byteLength > buffer.data.size() - bv.byteOffset)
            fail(name + ": buffer view " + std::to_string(a.bufferView) + " runs past the end of its buffer (" + std::to_string(buffer.data.size()) + " bytes)");
        if (a.count > 0) {
            // Overflow-safe form of byteOffset + stride * (count - 1) + elementSize <= byteLength.
            const size_t available = bv.byteLength;
            if (a.byteOffset > available || elementSize > available - a.byteOffset ||
                (a.count - 1) > (available - a.byteOffset - elementSize) / stride)
                fail(name + " declares " + std::to_string(a.count) + " elements, more than its buffer view holds");
        }
        AccessorView v;
        v.base = buffer.data.data() + bv.byteOffset + a.byteOffset;
        v.count = a.count;
        v.stride = stride;
        v.componentType = a.componentType;
        v.components = components;
        v.normalized = a.normalized;
        return v;
    }

    void addPrimitive(const tinygltf::Mesh& mesh, int primitiveIndex, const glm::dmat4& world) {
        const tinygltf::Primitive& prim = mesh.primitives[primitiveIndex];
        const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            ++skippedModes_;
            return;
        }
        const std::string where = "mesh '" + mesh.name + "' primitive " + std::to_string(primitiveIndex);
        auto positionIt = prim.attributes.find("POSITION");
        if (positionIt == prim.attributes.end()) {
            context_.warn(path_ + ": " + where + " has no POSITION attribute; skipped");
            return;
        }
        const AccessorView positions = view(positionIt->second, where + " POSITION");
        if (positions.components != 3) fail(where + ": POSITION is not a 3-component vector");
        std::optional<AccessorView> normals, uvs;
        if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
            normals = view(it->second, where + " NORMAL");
            if (normals->components != 3 || normals->count != positions.count) fail(where + ": NORMAL does not match POSITION");
        }
        if (auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end()) {
            uvs = view(it->second, where + " TEXCOORD_0");
            if (uvs->components != 2 || uvs->count != positions.count) fail(where + ": TEXCOORD_0 does not match POSITION");
        }

        // Corner list in the primitive's own vertex numbering.
        std::vector<std::uint32_t> corners;
        if (prim.indices >= 0) {
            const AccessorView idx = view(prim.indices, where + " indices");
            // glTF 2.0 (3.7.2.1): indices are unsigned byte, short or int scalars.
            if (idx.components != 1 || (idx.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                         idx.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                         idx.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
                fail(where + ": indices are not unsigned integer scalars");
            corners.resize(idx.count);
            for (size_t i = 0; i < idx.count; ++i) {
                const double v = idx.get(i, 0);
                if (v < 0 || v >= double(positions.count))
                    fail(where + ": index " + std::to_string(static_cast<long long>(v)) + " is out of range (" + std::to_string(positions.count) +
                         " vertices)");
                corners[i] = std::uint32_t(v);
            }
        } else {
            corners.resize(positions.count);
            for (size_t i = 0; i < positions.count; ++i) corners[i] = std::uint32_t(i);
        }
        std::vector<std::uint32_t> triangles = toTriangleList(mode, corners);
        if (scene_.triangleCount() + triangles.size() / 3 > options_.maxTriangles)
            fail("more than " + std::to_string(options_.maxTriangles) + " triangles (the limit of GltfLoadOptions::maxTriangles)");
        if (triangles.empty()) return;

        const glm::dmat3 normalMatrix = glm::inverseTranspose(glm::dmat3(world));
        const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;  // mirroring flips the winding
        const std::uint32_t baseVertex = std::uint32_t(scene_.vertices.size());
        for (size_t i = 0; i < positions.count; ++i) {
            SceneVertex v;
            const glm::dvec4 p = world * glm::dvec4(positions.get(i, 0), positions.get(i, 1), positions.get(i, 2), 1.0);
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) fail(where + ": vertex " + std::to_string(i) + " has a non-finite position");
            v.position = glm::vec3(p);
            if (normals) {
                glm::dvec3 n = normalMatrix * glm::dvec3(normals->get(i, 0), normals->get(i, 1), normals->get(i, 2));
                const double len = glm::length(n);
                v.normal = std::isfinite(len) && len > 0.0 ? glm::vec3(n / len) : glm::vec3(0.0f, 1.0f, 0.0f);
            }
            if (uvs) {
                v.uv = glm::vec2(float(uvs->get(i, 0)), float(uvs->get(i, 1)));
                if (!std::isfinite(v.uv.x) || !std::isfinite(v.uv.y)) v.uv = glm::vec2(0.0f);
            }
            scene_.vertices.push_back(v);
        }
        DrawRange range;
        range.firstIndex = std::uint32_t(scene_.indices.size());
        range.indexCount = std::uint32_t(triangles.size());
        range.material = prim.material >= 0 && prim.material < int(scene_.materials.size()) ? prim.material : -1;
        range.hasUv = uvs.has_value();
        for (size_t t = 0; t < triangles.size(); t += 3) {
            scene_.indices.push_back(baseVertex + triangles[t]);
            scene_.indices.push_back(baseVertex + triangles[t + (mirrored ? 2 : 1)]);
            scene_.indices.push_back(baseVertex + triangles[t + (mirrored ? 1 : 2)]);
        }
        scene_.ranges.push_back(range);
        if (!normals) computeNormals(scene_, range.firstIndex, range.indexCount);
    }

    static std::vector<std::uint32_t> toTriangleList(int mode, const std::vector<std::uint32_t>& c) {
        std::vector<std::uint32_t> out;
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            out.assign(c.begin(), c.begin() + (c.size() / 3) * 3);
        } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            for (size_t i = 2; i < c.size(); ++i) {
                if (i % 2 == 0) out.insert(out.end(), {c[i - 2], c[i - 1], c[i]});
                else out.insert(out.end(), {c[i - 1], c[i - 2], c[i]});  // keep a consistent winding
            }
        } else {
            for (size_t i = 2; i < c.size(); ++i) out.insert(out.end(), {c[0], c[i - 1], c[i]});
        }
        return out;
    }

    const std::string& path_;
    const tinygltf::Model& model_;
    Context& context_;
    const GltfLoadOptions& options_;
    Scene scene_;
    int skippedModes_ = 0;
};

std::string firstLine(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
    for (char& ch : text)
        if (ch == '\n' || ch == '\r') ch = ';';
    return text;
}

// The JSON text of a .gltf, or the JSON chunk of a .glb (header: magic, version, length; then chunk length, type,
// data); empty when the container is too short to hold one (tinygltf then names the problem).
std::string_view gltfJsonText(const std::string& bytes, bool binary) {
    if (!binary) return bytes;
    if (bytes.size() < 20) return {};
    std::uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    if (std::memcmp(bytes.data() + 16, "JSON", 4) != 0 || length > bytes.size() - 20) return {};
    return std::string_view(bytes).substr(20, length);
}

// A required extension changes what the data means (Draco-compressed geometry has no plain accessors): read
// without it, the file fails with a message about its symptom ("accessor[0] invalid bufferView") instead of its
// cause. So required extensions are checked first, against those the reader honours: KHR_mesh_quantization only
// widens the accessor types, which the reader converts (normalised or not) like any other.
void refuseUnsupportedRequiredExtensions(const std::string& bytes, bool binary, const std::string& path) {
    const nlohmann::json doc = nlohmann::json::parse(gltfJsonText(bytes, binary), nullptr, /*allow_exceptions=*/false);
    if (!doc.is_object() || !doc.contains("extensionsRequired") || !doc["extensionsRequired"].is_array()) return;
    std::string unsupported;
    for (const nlohmann::json& name : doc["extensionsRequired"]) {
        if (!name.is_string() || name.get<std::string>() == "KHR_mesh_quantization") continue;
        unsupported += (unsupported.empty() ? "" : ", ") + name.get<std::string>();
    }
    if (!unsupported.empty())
        throw InputError(path, "requires the glTF extension " + unsupported + ", which is not supported (export the scene without it, "
                               "e.g. without Draco compression)");
}

}  // namespace

Scene loadGltf(const std::string& path, Context& context, const GltfLoadOptions& options) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path, "file not found");
    if (std::filesystem::is_directory(path, ec)) throw InputError(path, "is a folder, not a glTF file");
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > options.maxFileBytes)
        throw InputError(path, "is " + std::to_string(size >> 20) + " MiB, above the limit of " + std::to_string(options.maxFileBytes >> 20) +
                                   " MiB (GltfLoadOptions::maxFileBytes)");
    const std::string base = std::filesystem::path(path).parent_path().string();
    return parseGltf(readWholeFile(path), base.empty() ? "." : base, path, context, options);
}

Scene parseGltf(const std::string& bytes, const std::string& baseDir, const std::string& path, Context& context,
                const GltfLoadOptions& options) {
    tinygltf::TinyGLTF loader;
    if (!options.loadImages) {
        loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) { return true; }, nullptr);
    }
    tinygltf::Model model;
    std::string err, warn;
    bool ok = false;
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    if (bytes.size() > std::numeric_limits<unsigned int>::max()) throw InputError(path, "is too large for the glTF reader");
    refuseUnsupportedRequiredExtensions(bytes, binary, path);
    try {
        ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                  static_cast<unsigned int>(bytes.size()), baseDir)
                    : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()), baseDir);
    } catch (const std::exception& e) {
        // tinygltf's JSON layer can throw on malformed documents.
        throw InputError(path, std::string("not a valid glTF file: ") + e.what());
    }
    if (!ok) throw InputError(path, "not a valid glTF file: " + (err.empty() ? std::string("unknown parse error") : firstLine(err)));
    if (!warn.empty()) context.warn(path + ": " + firstLine(warn));
    return GltfReader(path, model, context, options).read();
}

}  // namespace foldvr
