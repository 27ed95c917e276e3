// SceneRayCaster: the scene's triangles in an Embree 3 BVH, and cube faces ray cast through it exactly as
// camera.h's cubeMapFaces would render them in GL.
#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "foldvr/core/fold/sensitivity.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/camera.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

const char* errorName(RTCError code) {
    switch (code) {
        case RTC_ERROR_NONE: return "no error";
        case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
        case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
        case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
        case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
        case RTC_ERROR_CANCELLED: return "cancelled";
        default: return "unknown error";
    }
}

// One cube face's rays: direction of pixel (x, y) = forward + ndc.x / P00 right + ndc.y / P11 up, with right, up
// and -forward the rows of the face's view matrix and P the projection, i.e. the inverse of what GL does to a
// point. dot(direction, forward) = 1, so the hit distance t is the linear depth along the view axis, and the near
// and far planes are simply t's range.
struct FaceRays {
    glm::dvec3 forward, right, up;
    double ndcToRight, ndcToUp;  // 1 / P00, 1 / P11 (tan of the half field of view: 1 for a cube face)

    FaceRays(const ViewTransform& t) {
        right = {t.view[0][0], t.view[1][0], t.view[2][0]};
        up = {t.view[0][1], t.view[1][1], t.view[2][1]};
        forward = -glm::dvec3(t.view[0][2], t.view[1][2], t.view[2][2]);
        ndcToRight = 1.0 / t.projection[0][0];
        ndcToUp = 1.0 / t.projection[1][1];
    }
    // Pixel (x, y) of a resolution-square face, row 0 at the top (camera.h's convention).
    glm::dvec3 direction(int x, int y, int resolution) const {
        const double ndcX = (x + 0.5) / resolution * 2.0 - 1.0, ndcY = 1.0 - (y + 0.5) / resolution * 2.0;
        return forward + (ndcX * ndcToRight) * right + (ndcY * ndcToUp) * up;
    }
};

// Nearest-texel lookup of `layer` at a hit of triangle `t` at Embree barycentrics (u, v): the atlas UV
// interpolated in float as GL interpolates a vertex attribute, then the texel that contains it, clamped to the page
// (GL_NEAREST with CLAMP_TO_EDGE), on the page rounded as shaders/layer.frag does.
float sampleNearest(const Atlas& atlas, const std::vector<float>& layer, unsigned t, float u, float v) {
    if (atlas.pageSize <= 0 || atlas.pageCount <= 0) return 0.0f;
    const glm::vec3* c = &atlas.cornerUv[size_t(t) * 3];
    const glm::vec3 uv = (1.0f - u - v) * c[0] + u * c[1] + v * c[2];
    const int side = atlas.pageSize;
    const int page = std::clamp(int(std::floor(uv.z + 0.5f)), 0, atlas.pageCount - 1);
    const int x = std::clamp(int(std::floor(uv.x * float(side))), 0, side - 1);
    const int y = std::clamp(int(std::floor(uv.y * float(side))), 0, side - 1);
    return layer[atlas.texelIndex(page, x, y)];
}

}  // namespace

struct SceneRayCaster::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::mutex errorMutex;
    std::string lastError;  // Embree's message, set by its error callback (any thread)

    ~Impl() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
    // Throws the error Embree last reported on the device, if any.
    void throwIfError(const char* what) {
        const RTCError code = rtcGetDeviceError(device);
        if (code == RTC_ERROR_NONE) return;
        std::lock_guard<std::mutex> lock(errorMutex);
        throw Error(std::string("Embree: ") + what + ": " + (lastError.empty() ? errorName(code) : lastError));
    }

    int packetWidth = 1;    // rays per rtcIntersect call: 1, 4, 8 or 16

    // Casts one face; then calls hit(x, y, depth, triangle, u, v) for every pixel whose ray hits something within
    // [nearPlane, farPlane], rows top to bottom, each left to right: a fixed order whatever the packet width, so
    // sums over it are deterministic.
    template <class Hit>
    void castFace(glm::dvec3 eye, int face, int resolution, double nearPlane, double farPlane, Hit&& hit) const {
        FaceHits hits(resolution);
        const FaceRays rays(cubeMapFaces(eye, nearPlane, farPlane)[size_t(face)]);
        const glm::vec3 origin(eye);
        const float tnear = float(nearPlane), tfar = float(farPlane);
        switch (packetWidth) {
            case 16: castPackets<RTCRayHit16, 4, 4>(rays, origin, tnear, tfar, hits); break;
            case 8: castPackets<RTCRayHit8, 4, 2>(rays, origin, tnear, tfar, hits); break;
            case 4: castPackets<RTCRayHit4, 2, 2>(rays, origin, tnear, tfar, hits); break;
            default: castSingle(rays, origin, tnear, tfar, hits); break;
        }
        for (int y = 0, i = 0; y < resolution; ++y)
            for (int x = 0; x < resolution; ++x, ++i)
                if (hits.triangle[size_t(i)] != RTC_INVALID_GEOMETRY_ID)
                    hit(x, y, hits.depth[size_t(i)], hits.triangle[size_t(i)], hits.u[size_t(i)], hits.v[size_t(i)]);
    }

private:
    // One face's hits, row-major; triangle = RTC_INVALID_GEOMETRY_ID where the ray hit nothing.
    struct FaceHits {
        int resolution;
        std::vector<float> depth, u, v;
        std::vector<unsigned> triangle;
        explicit FaceHits(int r)
            : resolution(r), depth(size_t(r) * size_t(r)), u(depth.size()), v(depth.size()),
              triangle(depth.size(), RTC_INVALID_GEOMETRY_ID) {}
        void store(int x, int y, float t, unsigned tri, float hu, float hv) {
            const size_t i = size_t(y) * size_t(resolution) + size_t(x);
            depth[i] = t, triangle[i] = tri, u[i] = hu, v[i] = hv;
        }
    };

    static RTCIntersectContext coherentContext() {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // neighbouring pixels: neighbouring rays
        return context;
    }

    void castSingle(const FaceRays& rays, glm::vec3 origin, float tnear, float tfar, FaceHits& hits) const {
        RTCIntersectContext context = coherentContext();
        for (int y = 0; y < hits.resolution; ++y)
            for (int x = 0; x < hits.resolution; ++x) {
                const glm::vec3 d(rays.direction(x, y, hits.resolution));
                RTCRayHit r;
                r.ray.org_x = origin.x, r.ray.org_y = origin.y, r.ray.org_z = origin.z;
                r.ray.dir_x = d.x, r.ray.dir_y = d.y, r.ray.dir_z = d.z;
                r.ray.tnear = tnear, r.ray.tfar = tfar, r.ray.time = 0.0f;
                r.ray.mask = std::numeric_limits<unsigned>::max(), r.ray.id = 0, r.ray.flags = 0;
                r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                r.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(scene, &context, &r);
                if (r.hit.geomID != RTC_INVALID_GEOMETRY_ID) hits.store(x, y, r.ray.tfar, r.hit.primID, r.hit.u, r.hit.v);
            }
    }

    static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RTCRayHit4* r) { rtcIntersect4(valid, s, c, r); }
    static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RTCRayHit8* r) { rtcIntersect8(valid, s, c, r); }
    static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RTCRayHit16* r) { rtcIntersect16(valid, s, c, r); }

    // Packets of W x H pixel tiles: neighbouring rays share BVH nodes, which is where packets gain over single rays.
    template <class RayHit, int W, int H>
    void castPackets(const FaceRays& rays, glm::vec3 origin, float tnear, float tfar, FaceHits& hits) const {
        constexpr int N = W * H;
        RTCIntersectContext context = coherentContext();
        const int resolution = hits.resolution;
        for (int ty = 0; ty < resolution; ty += H)
            for (int tx = 0; tx < resolution; tx += W) {
                alignas(64) int valid[N];
                RayHit r;
                for (int k = 0; k < N; ++k) {
                    const int x = tx + k % W, y = ty + k / W;
                    valid[k] = x < resolution && y < resolution ? -1 : 0;
                    const glm::vec3 d(rays.direction(std::min(x, resolution - 1), std::min(y, resolution - 1), resolution));
                    r.ray.org_x[k] = origin.x, r.ray.org_y[k] = origin.y, r.ray.org_z[k] = origin.z;
                    r.ray.dir_x[k] = d.x, r.ray.dir_y[k] = d.y, r.ray.dir_z[k] = d.z;
                    r.ray.tnear[k] = tnear, r.ray.tfar[k] = tfar, r.ray.time[k] = 0.0f;
                    r.ray.mask[k] = std::numeric_limits<unsigned>::max(), r.ray.id[k] = 0, r.ray.flags[k] = 0;
                    r.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
                    r.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
                }
                intersect(valid, scene, &context, &r);
                for (int k = 0; k < N; ++k)
                    if (valid[k] && r.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID)
                        hits.store(tx + k % W, ty + k / W, r.ray.tfar[k], r.hit.primID[k], r.hit.u[k], r.hit.v[k]);
            }
    }
};

SceneRayCaster::SceneRayCaster(const Scene& scene, int packetWidth) : impl_(std::make_unique<Impl>()) {
    FOLDVR_CHECK(packetWidth == 0 || packetWidth == 1 || packetWidth == 4 || packetWidth == 8 || packetWidth == 16,
                 "packet width must be 0, 1, 4, 8 or 16");
    Impl& m = *impl_;
    m.device = rtcNewDevice(nullptr);
    if (!m.device)
        throw Error(std::string("Embree: could not create a device: ") + errorName(rtcGetDeviceError(nullptr)));
    rtcSetDeviceErrorFunction(
        m.device,
        [](void* user, RTCError, const char* message) {
            Impl* self = static_cast<Impl*>(user);
            std::lock_guard<std::mutex> lock(self->errorMutex);
            self->lastError = message ? message : "";
        },
        &m);
    if (packetWidth == 0) {
        // Only a width the ISA traces natively: Embree splits wider packets, which only adds overhead.
        packetWidth = rtcGetDeviceProperty(m.device, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)  ? 16
                      : rtcGetDeviceProperty(m.device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) ? 8
                      : rtcGetDeviceProperty(m.device, RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED) ? 4
                                                                                                   : 1;
    }
    m.packetWidth = packetWidth;

    m.scene = rtcNewScene(m.device);
    m.throwIfError("creating the scene");
    // HIGH quality (SAH with spatial splits): the scene is static and built once, then traced by 10^7 - 10^8 rays
    // (thousands of masses x 6 R^2), so build time hardly matters and any traversal gain is worth it. On the
    // gallery (393k triangles) HIGH and MEDIUM measured the same, 0.15 s to build and ~42 Mrays/s.
    rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_HIGH);
    // ROBUST: watertight triangle tests, so a ray along a shared edge cannot slip between two triangles (GL's
    // rasterisation has no such cracks, and the comparison with it would show them). No measurable cost here.
    rtcSetSceneFlags(m.scene, RTC_SCENE_FLAG_ROBUST);

    const size_t triangles = scene.triangleCount();
    for (size_t i = 0; i < triangles * 3; ++i)  // before any Embree object that a throw would leak
        FOLDVR_CHECK(scene.indices[i] < scene.vertices.size(), "scene index out of range");
    if (triangles > 0) {
        RTCGeometry geometry = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
        m.throwIfError("creating the triangle geometry");
        // Embree's own buffers (padded for its SIMD loads) rather than Scene's interleaved vertices.
        auto* positions = static_cast<float*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), scene.vertices.size()));
        auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles));
        if (!positions || !indices) {
            rtcReleaseGeometry(geometry);
            m.throwIfError("allocating the triangle buffers");
            throw Error("Embree: could not allocate the triangle buffers");
        }
        for (size_t i = 0; i < scene.vertices.size(); ++i)
            for (int k = 0; k < 3; ++k) positions[3 * i + size_t(k)] = scene.vertices[i].position[k];
        for (size_t i = 0; i < triangles * 3; ++i) indices[i] = scene.indices[i];
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(m.scene, geometry);  // geometry id 0; primID = scene triangle index
        rtcReleaseGeometry(geometry);
    }
    rtcCommitScene(m.scene);
    m.throwIfError("building the BVH");
}

SceneRayCaster::~SceneRayCaster() = default;

int SceneRayCaster::packetWidth() const { return impl_->packetWidth; }

void SceneRayCaster::castCubeFace(glm::dvec3 eye, int face, int resolution, const Atlas& atlas,
                                  const std::vector<float>& layer, ImageFloat& value, ImageFloat& depth,
                                  double nearPlane, double farPlane) const {
    FOLDVR_CHECK(face >= 0 && face < 6, "cube face out of range");
    FOLDVR_CHECK(resolution > 0 && resolution <= 16384, "cube face resolution out of range");
    FOLDVR_CHECK(layer.size() == atlas.texelTriangle.size(), "layer size does not match the atlas");
    value = ImageFloat(resolution, resolution);
    depth = ImageFloat(resolution, resolution);
    impl_->castFace(eye, face, resolution, nearPlane, farPlane, [&](int x, int y, float t, unsigned tri, float u, float v) {
        FOLDVR_CHECK(size_t(tri) * 3 < atlas.cornerUv.size(), "atlas does not belong to this scene");
        value.at(x, y) = sampleNearest(atlas, layer, tri, u, v);
        depth.at(x, y) = t;
    });
}

double SceneRayCaster::cubeSumLayerTimesDepth(glm::dvec3 eye, const Atlas& atlas, const std::vector<float>& layer,
                                              const SensitivityOptions& options) const {
    FOLDVR_CHECK(layer.size() == atlas.texelTriangle.size(), "layer size does not match the atlas");
    double sum = 0.0;
    for (int face = 0; face < 6; ++face)
        impl_->castFace(eye, face, options.resolution, options.nearPlane, options.farPlane,
                        [&](int, int, float t, unsigned tri, float u, float v) {
                            FOLDVR_CHECK(size_t(tri) * 3 < atlas.cornerUv.size(), "atlas does not belong to this scene");
                            sum += double(sampleNearest(atlas, layer, tri, u, v)) * double(t);
                        });
    return sum;
}

}  // namespace foldvr
