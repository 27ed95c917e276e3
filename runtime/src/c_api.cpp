// The C API (foldvr_runtime.h) over LoadedPackage, Tracker and featureBufferAround: every call catches what the
// C++ layer throws and turns it into a status and a per-thread message.
#include "foldvr_runtime.h"

#include <cmath>
#include <exception>
#include <new>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "foldvr/runtime/errors.h"
#include "foldvr/runtime/geodesic_quads.h"
#include "foldvr/runtime/loaded_package.h"
#include "foldvr/runtime/tracker.h"

struct foldvr_package {
    foldvr::LoadedPackage loaded;
};
struct foldvr_tracker {
    const foldvr_package* package;
    foldvr::Tracker tracker;
};
struct foldvr_feature_window {
    const foldvr_package* package;
    foldvr::FeatureBuffer buffer;
    std::vector<float> rgba;
};

namespace {

thread_local std::string lastError;

foldvr_status fail(foldvr_status status, const std::string& message) {
    lastError = message;
    return status;
}

// Runs body (returning nothing), mapping exceptions to statuses.
template <class Body> foldvr_status guarded(Body&& body) {
    try {
        body();
        return FOLDVR_OK;
    } catch (const foldvr::InputError& e) {
        return fail(FOLDVR_ERROR_INPUT, e.what());
    } catch (const std::bad_alloc&) {
        return fail(FOLDVR_ERROR_INPUT, "out of memory");
    } catch (const std::exception& e) {
        return fail(FOLDVR_ERROR_INTERNAL, e.what());
    } catch (...) {
        return fail(FOLDVR_ERROR_INTERNAL, "unknown error");
    }
}

glm::dvec2 xz(const float* p) { return {p[0], p[1]}; }

bool validQuad(const foldvr_package* p, int quad) { return quad >= 0 && size_t(quad) < p->loaded.mesh().quadCount(); }

}  // namespace

extern "C" {

uint32_t foldvr_runtime_package_version(void) { return foldvr::kPackageFormatVersion; }
const char* foldvr_last_error(void) { return lastError.c_str(); }

foldvr_status foldvr_package_open(const char* path, foldvr_package** out) {
    if (!path || !out) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_package_open: null argument");
    *out = nullptr;
    return guarded([&] { *out = new foldvr_package{foldvr::LoadedPackage::open(path)}; });
}

void foldvr_package_close(foldvr_package* package) { delete package; }

const char* foldvr_package_manifest(const foldvr_package* p) { return p ? p->loaded.package().manifest.c_str() : ""; }
const char* foldvr_package_scene_fingerprint(const foldvr_package* p) {
    return p ? p->loaded.package().info.sceneFingerprint.c_str() : "";
}
size_t foldvr_package_quad_count(const foldvr_package* p) { return p ? p->loaded.mesh().quadCount() : 0; }
size_t foldvr_package_triangle_count(const foldvr_package* p) { return p ? p->loaded.package().triangleHome.size() : 0; }

foldvr_status foldvr_package_render_parameters(const foldvr_package* p, foldvr_render_parameters* out) {
    if (!p || !out) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_package_render_parameters: null argument");
    const foldvr::PackageInfo& info = p->loaded.package().info;
    out->epsilon = float(info.render.epsilon);
    out->s_max = float(info.render.sMax);
    out->geodesic_radius = float(info.render.geodesicRadius);
    out->field_of_view_degrees = float(info.render.fieldOfViewDegrees);
    out->eye_height = float(info.eyeHeight);
    out->floor_height = float(p->loaded.mesh().floorHeight());
    out->refinement = info.render.refinement ? 1 : 0;
    for (int k = 0; k < 4; ++k) {
        out->space_xz[2 * k] = float(info.space[size_t(k)].x);
        out->space_xz[2 * k + 1] = float(info.space[size_t(k)].y);
    }
    out->fog_start = float(p->loaded.fogBand().start);
    out->fog_end = float(p->loaded.fogBand().end);
    out->fog_grey = float(info.render.fogGrey);
    out->occlusion_along_mesh = info.render.occlusionAlongMesh ? 1 : 0;
    out->shown_faces_only = info.render.shownFacesOnly ? 1 : 0;
    out->occlusion_slack = float(medianQuadDiagonal(p->loaded.mesh()));
    return FOLDVR_OK;
}

foldvr_status foldvr_map_point(const foldvr_package* p, const float v[2], float out[2]) {
    if (!p || !v || !out) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_map_point: null argument");
    return guarded([&] {
        const glm::dvec2 m = p->loaded.mapPoint(xz(v));
        out[0] = float(m.x);
        out[1] = float(m.y);
    });
}

foldvr_status foldvr_map_points(const foldvr_package* p, const float* in, size_t count, float* out) {
    if (!p || (count > 0 && (!in || !out))) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_map_points: null argument");
    return guarded([&] {
        for (size_t i = 0; i < count; ++i) {
            const glm::dvec2 m = p->loaded.mapPoint({in[3 * i], in[3 * i + 2]});
            const float y = in[3 * i + 1];
            out[3 * i] = float(m.x);
            out[3 * i + 1] = y;
            out[3 * i + 2] = float(m.y);
        }
    });
}

foldvr_status foldvr_quad_centroid(const foldvr_package* p, int quad, float out[2]) {
    if (!p || !out) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_quad_centroid: null argument");
    if (!validQuad(p, quad)) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_quad_centroid: no quad " + std::to_string(quad));
    const glm::dvec2 c = p->loaded.mesh().centroid(quad);
    out[0] = float(c.x);
    out[1] = float(c.y);
    return FOLDVR_OK;
}

int foldvr_nearest_quad(const foldvr_package* p, const float v[2]) {
    if (!p || !v) return -1;
    return p->loaded.map().nearestQuad(xz(v));
}

foldvr_status foldvr_prepare_vertices(const foldvr_package* p, const float* in, size_t count, int home, foldvr_vertex_attributes* out) {
    if (!p || (count > 0 && (!in || !out))) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_prepare_vertices: null argument");
    if (!validQuad(p, home)) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_prepare_vertices: no quad " + std::to_string(home));
    return guarded([&] {
        for (size_t i = 0; i < count; ++i) {
            const foldvr::RedirectedVertex v = p->loaded.prepareVertex({in[3 * i], in[3 * i + 1], in[3 * i + 2]}, {0, 0}, home);
            out[i] = {{v.mapped.x, v.mapped.y}, {v.localMaxMapped.x, v.localMaxMapped.y},
                      {v.jacobian.x, v.jacobian.y, v.jacobian.z, v.jacobian.w}, {v.homeST.x, v.homeST.y}, v.offMesh};
        }
    });
}

foldvr_status foldvr_tracker_create(const foldvr_package* p, int start, foldvr_tracker** out) {
    if (!p || !out) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_tracker_create: null argument");
    *out = nullptr;
    if (!validQuad(p, start)) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_tracker_create: no quad " + std::to_string(start));
    return guarded([&] { *out = new foldvr_tracker{p, foldvr::Tracker(p->loaded.mesh(), p->loaded.map(), start)}; });
}

void foldvr_tracker_destroy(foldvr_tracker* t) { delete t; }

foldvr_status foldvr_tracker_update(foldvr_tracker* t, const float physical[2], float physicalYaw, foldvr_tracked_pose* out) {
    if (!t || !physical || !out) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_tracker_update: null argument");
    if (!std::isfinite(physical[0]) || !std::isfinite(physical[1]) || !std::isfinite(physicalYaw))
        return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_tracker_update: the pose is not finite");
    return guarded([&] {
        const foldvr::Tracker::Result r = t->tracker.update(xz(physical));
        out->quad = r.quad;
        out->virtual_xz[0] = float(r.virtualPosition.x);
        out->virtual_xz[1] = float(r.virtualPosition.y);
        out->on_mesh = r.onMesh ? 1 : 0;
        out->virtual_yaw_degrees = float(foldvr::virtualYawDegrees(t->package->loaded.map(), r.virtualPosition, physicalYaw));
        t->tracker.faced(out->virtual_yaw_degrees);
    });
}

int foldvr_package_rigid_view(const foldvr_package* p) { return p && p->loaded.render().rigidView ? 1 : 0; }

foldvr_status foldvr_rigid_view_yaw(const foldvr_package* p, int quad, const float v[2], float physicalYaw, float* out) {
    if (!p || !v || !out || !validQuad(p, quad)) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_rigid_view_yaw: null argument or no such quad");
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(physicalYaw))
        return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_rigid_view_yaw: the pose is not finite");
    return guarded([&] { *out = float(p->loaded.rigidView().viewYawDegrees(quad, xz(v), physicalYaw)); });
}

foldvr_status foldvr_tracker_view_yaw(const foldvr_tracker* t, float physicalYaw, float* out) {
    if (!t || !out) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_tracker_view_yaw: null argument");
    if (!std::isfinite(physicalYaw)) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_tracker_view_yaw: the yaw is not finite");
    return guarded([&] {
        const foldvr::Tracker& tracker = t->tracker;
        *out = float(t->package->loaded.rigidView().viewYawDegrees(tracker.currentQuad(), tracker.currentVirtualPosition(),
                                                                   physicalYaw, tracker.walking()));
    });
}

size_t foldvr_fog_corner_distances(const foldvr_package* p, int quad, const float v[2], float* distances, size_t capacity) {
    if (!p || !v || !validQuad(p, quad) || (capacity > 0 && !distances)) {
        fail(FOLDVR_ERROR_ARGUMENT, "foldvr_fog_corner_distances: null argument or no such quad");
        return 0;
    }
    std::vector<glm::vec4> corners;
    const foldvr_status status = guarded([&] {
        corners = foldvr::fogCornerDistancesAround(p->loaded.mesh(), quad, xz(v), p->loaded.render().geodesicRadius, p->loaded.fogBand());
    });
    if (status != FOLDVR_OK) return 0;
    for (size_t q = 0; q < corners.size() && q < capacity; ++q)
        for (int k = 0; k < 4; ++k) distances[4 * q + size_t(k)] = corners[q][k];
    return corners.size();
}

size_t foldvr_triangles_near(const foldvr_package* p, int quad, const float v[2], uint32_t* triangles, size_t capacity) {
    if (!p || !v || !validQuad(p, quad)) {
        fail(FOLDVR_ERROR_ARGUMENT, "foldvr_triangles_near: null argument or no such quad");
        return 0;
    }
    std::vector<std::uint32_t> near;
    if (guarded([&] { near = p->loaded.trianglesNear(quad, xz(v)); }) != FOLDVR_OK) return 0;
    if (triangles)
        for (size_t i = 0; i < near.size() && i < capacity; ++i) triangles[i] = near[i];
    return near.size();
}

size_t foldvr_triangles_near_with_homes(const foldvr_package* p, int quad, const float v[2], uint32_t* triangles,
                                        int32_t* homes, size_t capacity) {
    if (!p || !v || !validQuad(p, quad)) {
        fail(FOLDVR_ERROR_ARGUMENT, "foldvr_triangles_near_with_homes: null argument or no such quad");
        return 0;
    }
    std::vector<foldvr::LoadedPackage::DrawnTriangle> near;
    if (guarded([&] { near = p->loaded.trianglesNearWithHomes(quad, xz(v)); }) != FOLDVR_OK) return 0;
    for (size_t i = 0; i < near.size() && i < capacity; ++i) {
        if (triangles) triangles[i] = near[i].triangle;
        if (homes) homes[i] = near[i].home;
    }
    return near.size();
}

size_t foldvr_triangle_homes(const foldvr_package* p, uint32_t triangle, int32_t* homes, size_t capacity) {
    if (!p || triangle >= p->loaded.package().triangleHome.size()) {
        fail(FOLDVR_ERROR_ARGUMENT, "foldvr_triangle_homes: null package or no such triangle");
        return 0;
    }
    const std::vector<int> all = p->loaded.homesOf(triangle);
    if (homes)
        for (size_t i = 0; i < all.size() && i < capacity; ++i) homes[i] = all[i];
    return all.size();
}

foldvr_status foldvr_feature_window_create(const foldvr_package* p, foldvr_feature_window** out) {
    if (!p || !out) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_feature_window_create: null argument");
    *out = nullptr;
    return guarded([&] { *out = new foldvr_feature_window{p, {}, {}}; });
}

void foldvr_feature_window_destroy(foldvr_feature_window* w) { delete w; }

foldvr_status foldvr_feature_window_update(foldvr_feature_window* w, const float v[2], float margin) {
    if (!w || !v) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_feature_window_update: null argument");
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !(margin >= 0.0f && margin <= 1000.0f))
        return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_feature_window_update: position not finite or margin outside [0, 1000] m");
    return guarded([&] {
        w->package->loaded.featureWindow(xz(v), margin, w->buffer);
        const size_t n = w->buffer.density.size();
        w->rgba.resize(4 * n);
        for (size_t i = 0; i < n; ++i) {
            w->rgba[4 * i] = w->buffer.density[i];
            w->rgba[4 * i + 1] = w->buffer.localMax[i].x;
            w->rgba[4 * i + 2] = w->buffer.localMax[i].y;
            w->rgba[4 * i + 3] = 0.0f;
        }
    });
}

foldvr_status foldvr_feature_window_get(const foldvr_feature_window* w, foldvr_feature_window_info* out) {
    if (!w || !out) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_feature_window_get: null argument");
    out->origin_xz[0] = float(w->buffer.origin.x);
    out->origin_xz[1] = float(w->buffer.origin.y);
    out->offset[0] = w->buffer.offset.x;
    out->offset[1] = w->buffer.offset.y;
    out->texel_size = float(w->buffer.texelSize);
    out->width = w->buffer.width;
    out->height = w->buffer.height;
    out->rgba = w->rgba.data();
    return FOLDVR_OK;
}

foldvr_status foldvr_redirect_vertex(const foldvr_package* p, const foldvr_feature_window* w, const float in[3],
                                     const foldvr_vertex_attributes* a, float out[3]) {
    if (!p || !w || !in || !a || !out) return fail(FOLDVR_ERROR_ARGUMENT, "foldvr_redirect_vertex: null argument");
    return guarded([&] {
        foldvr::RedirectedVertex v;
        v.position = {in[0], in[1], in[2]};
        v.mapped = {a->mapped[0], a->mapped[1]};
        v.localMaxMapped = {a->local_max_mapped[0], a->local_max_mapped[1]};
        v.jacobian = {a->jacobian[0], a->jacobian[1], a->jacobian[2], a->jacobian[3]};
        const glm::vec3 r = foldvr::redirectVertex(v, w->buffer, p->loaded.render());
        out[0] = r.x;
        out[1] = r.y;
        out[2] = r.z;
    });
}

const char* foldvr_redirection_glsl(void) { return foldvr::redirectionGlsl(); }

}  // extern "C"
