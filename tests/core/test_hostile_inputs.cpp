// Hostile and huge inputs (docs/robustness.md): declared counts far beyond the file, indices out of range, NaN
// positions, a 10-million-quad navigation mesh, an 8k x 8k texture. Each gives a clear error or a documented limit,
// quickly, without the memory a naive reader would ask for (docs/robustness.md lists the limits).
#include <chrono>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "foldvr/core/features/feature_map_io.h"
#include "foldvr/core/fold/fold_stage.h"
#include "foldvr/core/navmesh/navmesh.h"
#include "foldvr/core/project/context.h"
#include "foldvr/core/scene/gltf_loader.h"
#include "foldvr/core/scene/image.h"
#include "foldvr/runtime/errors.h"
#include "test_support.h"

using namespace foldvr;

namespace {

// Sanitized builds run several times slower: the 10 s budgets are checked in plain builds only.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string base64(const std::string& bytes) {
    static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const unsigned a = static_cast<unsigned char>(bytes[i]), b = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0,
                       c = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0;
        const unsigned v = (a << 16) | (b << 8) | c;
        out += alphabet[(v >> 18) & 63];
        out += alphabet[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? alphabet[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? alphabet[v & 63] : '=';
    }
    return out;
}

// One triangle primitive over `positions` (float x, y, z each) with optional 16-bit indices; `bufferLength` and
// `count` are what the file declares (by default, the truth).
std::string triangleGltf(const std::vector<float>& positions, const std::vector<std::uint16_t>& indices, long long declaredCount = -1,
                         long long declaredBufferLength = -1) {
    std::string data(reinterpret_cast<const char*>(positions.data()), positions.size() * 4);
    const size_t indexOffset = data.size();
    data.append(reinterpret_cast<const char*>(indices.data()), indices.size() * 2);
    const long long count = declaredCount >= 0 ? declaredCount : (long long)(positions.size() / 3);
    const long long length = declaredBufferLength >= 0 ? declaredBufferLength : (long long)data.size();
    std::string accessors = "{\"bufferView\":0,\"componentType\":5126,\"count\":" + std::to_string(count) + ",\"type\":\"VEC3\"}";
    std::string views = "{\"buffer\":0,\"byteLength\":" + std::to_string(positions.size() * 4) + "}";
    std::string primitive = "{\"attributes\":{\"POSITION\":0}";
    if (!indices.empty()) {
        accessors += ",{\"bufferView\":1,\"componentType\":5123,\"count\":" + std::to_string(indices.size()) + ",\"type\":\"SCALAR\"}";
        views += ",{\"buffer\":0,\"byteOffset\":" + std::to_string(indexOffset) + ",\"byteLength\":" + std::to_string(indices.size() * 2) + "}";
        primitive += ",\"indices\":1";
    }
    primitive += "}";
    return "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],\"meshes\":[{\"primitives\":[" +
           primitive + "]}],\"accessors\":[" + accessors + "],\"bufferViews\":[" + views + "],\"buffers\":[{\"byteLength\":" +
           std::to_string(length) + ",\"uri\":\"data:application/octet-stream;base64," + base64(data) + "\"}]}";
}

std::string refusal(const std::string& gltf) {
    RecordingContext context;
    try {
        parseGltf(gltf, ".", "hostile.gltf", context);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 0, 1};

}  // namespace

TEST(HostileInputs, GltfSanityOfTheBuilder) {
    RecordingContext context;
    EXPECT_EQ(parseGltf(triangleGltf(kTriangle, {0, 1, 2}), ".", "ok.gltf", context).triangleCount(), 1u);
}

TEST(HostileInputs, GltfAccessorCountFarBeyondItsBuffer) {
    const std::string message = refusal(triangleGltf(kTriangle, {}, 2'000'000'000));
    EXPECT_NE(message.find("hostile.gltf"), std::string::npos) << message;
    EXPECT_FALSE(message.empty());
}

TEST(HostileInputs, GltfBufferLengthFarBeyondItsData) {
    const std::string message = refusal(triangleGltf(kTriangle, {0, 1, 2}, -1, 1'000'000'000'000LL));
    EXPECT_NE(message.find("hostile.gltf"), std::string::npos) << message;
}

TEST(HostileInputs, GltfIndexOutOfRange) {
    const std::string message = refusal(triangleGltf(kTriangle, {0, 1, 60000}));
    EXPECT_NE(message.find("index"), std::string::npos) << message;
}

TEST(HostileInputs, GltfNanPosition) {
    std::vector<float> p = kTriangle;
    p[4] = std::nanf("");
    const std::string message = refusal(triangleGltf(p, {0, 1, 2}));
    EXPECT_NE(message.find("non-finite position"), std::string::npos) << message;
    p[4] = INFINITY;
    EXPECT_NE(refusal(triangleGltf(p, {0, 1, 2})).find("non-finite position"), std::string::npos);
}

TEST(HostileInputs, TenMillionQuadNavMeshStopsAtTheDocumentedLimit) {
    // A 3163 x 3163 grid of 1 m quads (10.0 million quads, 10.0 million vertices, 560 MB of OBJ text).
    constexpr int n = 3163;
    std::string obj;
    obj.reserve(size_t(600) << 20);
    char line[96];
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) obj.append(line, size_t(std::snprintf(line, sizeof line, "v %d 0 %d\n", i, j)));
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int a = j * (n + 1) + i + 1;
            obj.append(line, size_t(std::snprintf(line, sizeof line, "f %d %d %d %d\n", a, a + n + 1, a + n + 2, a + 1)));
        }
    const auto start = std::chrono::steady_clock::now();
    try {
        parseObj(obj, "huge.obj");
        FAIL() << "a 10-million-quad mesh was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("huge.obj: line 4000001: more than 4000000 vertices"), std::string::npos) << e.what();
    }
    if (!kSanitized) EXPECT_LT(secondsSince(start), 10.0);
    // The face limit, with few vertices: faces reusing them.
    std::string faces = "v 0 0 0\nv 0 0 1\nv 1 0 1\nv 1 0 0\n";
    ObjLimits limits;
    limits.maxFaces = 1000;
    for (int i = 0; i < 1001; ++i) faces += "f 1 2 3 4\n";
    EXPECT_THROW(parseObj(faces, "faces.obj", limits), InputError);
}

TEST(HostileInputs, EightKTextureIsScaledDownToTheDocumentedSide) {
    const auto dir = test::scratchDir();
    ImageRGBA8 big(8192, 8192);
    for (int y = 0; y < big.height; ++y)
        for (int x = 0; x < big.width; ++x) {
            std::uint8_t* p = big.at(x, y);
            p[0] = std::uint8_t(x >> 5), p[1] = std::uint8_t(y >> 5), p[2] = 128, p[3] = 255;
        }
    writePng((dir / "big.png").string(), big);
    // The triangle with a material textured by big.png.
    std::string gltf = triangleGltf(kTriangle, {0, 1, 2});
    gltf.insert(gltf.size() - 1, ",\"images\":[{\"uri\":\"big.png\"}],\"textures\":[{\"source\":0}],"
                                 "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}]");
    const size_t at = gltf.find("\"attributes\"");
    gltf.insert(at, "\"material\":0,");
    test::writeFile(dir / "big.gltf", gltf);
    RecordingContext context;
    const auto start = std::chrono::steady_clock::now();
    const Scene scene = loadGltf((dir / "big.gltf").string(), context);
    if (!kSanitized) EXPECT_LT(secondsSince(start), 10.0);
    ASSERT_EQ(scene.images.size(), 1u);
    EXPECT_EQ(scene.images[0].width, 4096);
    EXPECT_EQ(scene.images[0].height, 4096);
    // Area-filtered: texel (100, 200) averages source texels 200-201 x 400-401, whose red is x >> 5 = 6.
    EXPECT_EQ(scene.images[0].rgba[(size_t(200) * 4096 + 100) * 4], 6);
    EXPECT_NE(context.warnings.find("scaled down to 4096 x 4096"), std::string::npos) << context.warnings;
}

TEST(HostileInputs, FeatureMapDeclaringMoreTexelsThanItHolds) {
    std::string bytes("FOLDVRFM", 8);
    auto put = [&](auto v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); };
    put(std::uint32_t(1)), put(std::uint32_t(65536)), put(std::uint32_t(65536)), put(std::uint64_t(0)), put(std::uint64_t(1)),
        put(std::uint64_t(1));
    // 65536^3 texels declared (and, wrapped, 0): refused before anything is allocated.
    bytes += std::string(64, '\0');
    EXPECT_THROW(decodeFeatureMap(bytes, "hostile.bin"), InputError);
}

TEST(HostileInputs, DerivedJsonWithFieldsOfAnotherTypeIsAnInputError) {
    const auto dir = test::scratchDir();
    const NavMesh mesh = NavMesh::load(test::dataPath("navmesh/valid/L_shape.obj").string());
    for (const char* text : {"{\"format\": 5}", "{\"format\": [\"foldvr-fold\"]}",
                             "{\"format\": \"foldvr-fold\", \"vertices\": 3, \"masses\": []}"}) {
        test::writeFile(dir / "fold.json", text);
        try {
            loadFolding(dir.string(), mesh);
            ADD_FAILURE() << "accepted " << text;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("fold.json"), std::string::npos) << e.what();
        }
    }
}
