/* FoldVR runtime: the C API a VR application uses to play a redirection package (docs/integration.md).
 *
 * Coordinates: metres, right-handed, +Y up; the "top view" of a point (x, y, z) is (x, z). Virtual = the scene as
 * authored; physical = the tracked room P. The height y is never changed by the redirection.
 *
 * Threads: a foldvr_package is immutable once opened; any number of threads may call the functions that take a
 * const foldvr_package* at once. A tracker or feature window belongs to one user and one thread at a time.
 *
 * Errors: functions returning foldvr_status give FOLDVR_OK or an error; foldvr_last_error() then holds a one-line
 * message for this thread. No function throws, aborts or exits. */
#ifndef FOLDVR_RUNTIME_H
#define FOLDVR_RUNTIME_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct foldvr_package foldvr_package;
typedef struct foldvr_tracker foldvr_tracker;
typedef struct foldvr_feature_window foldvr_feature_window;

typedef enum foldvr_status {
    FOLDVR_OK = 0,
    FOLDVR_ERROR_INPUT = 1,    /* the package file is missing, truncated, corrupt or of another version */
    FOLDVR_ERROR_ARGUMENT = 2, /* a null pointer or an index out of range */
    FOLDVR_ERROR_INTERNAL = 3  /* a bug in FoldVR: please report the message */
} foldvr_status;

/* The package format version this runtime reads. */
uint32_t foldvr_runtime_package_version(void);
/* The message of this thread's last failed call, "" when none failed. */
const char* foldvr_last_error(void);

/* ---- Package ---- */
foldvr_status foldvr_package_open(const char* path, foldvr_package** out);
void foldvr_package_close(foldvr_package* package); /* null is fine */
const char* foldvr_package_manifest(const foldvr_package* package);           /* JSON */
const char* foldvr_package_scene_fingerprint(const foldvr_package* package);  /* 16 hex digits */
size_t foldvr_package_quad_count(const foldvr_package* package);
size_t foldvr_package_triangle_count(const foldvr_package* package); /* triangles of the scene it was baked on */

typedef struct foldvr_render_parameters {
    float epsilon;         /* metres: uniform uFoldvrEpsilon */
    float s_max;           /* uniform uFoldvrSMax */
    float geodesic_radius; /* metres along M within which faces are drawn */
    float field_of_view_degrees;
    float eye_height;      /* metres above the floor */
    float floor_height;    /* y of the navigation mesh */
    int refinement;        /* 0: draw with the global step alone (p') */
    float space_xz[8];     /* the physical space's 4 corners, counter-clockwise */
    /* The fog (docs/method.md "Draw radius and fog"): a face is clear before fog_start metres along M from the user
     * and all fog_grey from fog_end, which lies inside geodesic_radius, so what the radius cuts has faded. Pass
     * both to foldvrFog (foldvr_redirection_glsl); fog_start == fog_end: no fog. */
    float fog_start, fog_end; /* metres along M */
    float fog_grey;           /* grey level of the fog colour, 0-1 */
    /* Which faces a pixel shows (docs/integration.md "Which faces a pixel shows"). occlusion_along_mesh: write
     * foldvrOcclusionDepth(eye distance, distance along M + off_mesh) as the fragment's depth, so a face from another
     * fold stays behind the visitor's surroundings. shown_faces_only: draw only the triangles a face-id pass from
     * the virtual eye (the conventional view) shows. 0 and 0: the paper's frame. */
    int occlusion_along_mesh;
    int shown_faces_only;
    float occlusion_slack;    /* metres: foldvrOcclusionDepth's slack (the median quad diagonal of M) */
} foldvr_render_parameters;
foldvr_status foldvr_package_render_parameters(const foldvr_package* package, foldvr_render_parameters* out);

/* ---- Mapping (virtual -> physical) ---- */
/* The global step p -> p' of one top-view point. */
foldvr_status foldvr_map_point(const foldvr_package* package, const float virtual_xz[2], float physical_xz[2]);
/* The global step of `count` points (x, y, z each, packed); y is kept. out may be in. */
foldvr_status foldvr_map_points(const foldvr_package* package, const float* virtual_xyz, size_t count, float* physical_xyz);
/* The centroid of quad `quad` of M (virtual top view). */
foldvr_status foldvr_quad_centroid(const foldvr_package* package, int quad, float virtual_xz[2]);
/* The quad of M nearest to a virtual top-view point: the home quad of a face whose centroid it is. */
int foldvr_nearest_quad(const foldvr_package* package, const float virtual_xz[2]);

/* Per-vertex inputs of the detail-preserving vertex program (shader attributes), for the vertices of faces drawn
 * from home quad `home_quad`; computed once per mesh, offline or at load time. */
typedef struct foldvr_vertex_attributes {
    float mapped[2];           /* p' */
    float local_max_mapped[2]; /* p'_max */
    float jacobian[4];         /* J at p_max, column-major; all 0 where the vertex keeps p' */
    float home_st[2];          /* bilinear (s, t) in the home quad, clamped to [0, 1]: where the fog reads */
    float off_mesh;            /* metres from the vertex to its home quad: added to its distance along M */
} foldvr_vertex_attributes;
foldvr_status foldvr_prepare_vertices(const foldvr_package* package, const float* virtual_xyz, size_t count, int home_quad,
                                      foldvr_vertex_attributes* out);

/* ---- Per frame ---- */
/* Tracking: the user's physical pose -> the quad of M they are in and their virtual pose. Yaw in degrees, 0 looking
 * along -Z, counter-clockwise seen from above. */
typedef struct foldvr_tracked_pose {
    int quad;
    float virtual_xz[2];
    float virtual_yaw_degrees;
    int on_mesh; /* 0: the physical point is off every quad of M' (the pose is clamped to the current quad) */
} foldvr_tracked_pose;
foldvr_status foldvr_tracker_create(const foldvr_package* package, int start_quad, foldvr_tracker** out);
void foldvr_tracker_destroy(foldvr_tracker* tracker);
foldvr_status foldvr_tracker_update(foldvr_tracker* tracker, const float physical_xz[2], float physical_yaw_degrees,
                                    foldvr_tracked_pose* out);

/* The rigid view (docs/integration.md "The rigid view"): 1 when the package is played by drawing the scene as it
 * is, unmapped and with no radius or fog, from a virtual camera at the tracked virtual position (x, z), the eye's
 * height, and the yaw foldvr_tracker_view_yaw gives for the head's physical yaw (pitch and roll as the head's);
 * 0 when it is played mapped into P with the vertex program (foldvr_redirection_glsl). */
int foldvr_package_rigid_view(const foldvr_package* package);
/* The virtual camera's yaw for a physical head yaw at the tracker's last pose: the head's yaw turned by the
 * folding's rotation around the user along the way they walk (the tracker keeps their steps, and before the first
 * step the way the head faced at foldvr_tracker_update), so that walking straight ahead moves the scene toward
 * the middle of the view; continuous as the user walks. What to call
 * each frame after foldvr_tracker_update. */
foldvr_status foldvr_tracker_view_yaw(const foldvr_tracker* tracker, float physical_yaw_degrees, float* view_yaw_degrees);
/* The same without a walking direction, at any tracked pose (its quad and virtual position): the folding's
 * rotation fitted around the user alike in every direction. Where the folding shears, a visitor walking with it
 * sees the scene slide sideways by up to the shear (docs/method.md "The rigid view"). */
foldvr_status foldvr_rigid_view_yaw(const foldvr_package* package, int quad, const float virtual_xz[2], float physical_yaw_degrees,
                                    float* view_yaw_degrees);

/* The fog's input for this frame: for quads 0..capacity-1 of M, the distances along M from the user (at
 * virtual_xz in quad `quad`) to its 4 corners, 4 floats per quad, capped at fog_end (out of reach reads as all fog).
 * A vertex's distance is foldvrDistanceAlongMesh(its home quad's 4 values, home_st) + off_mesh; a fragment that is
 * all fog is discarded. Returns the quad count. */
size_t foldvr_fog_corner_distances(const foldvr_package* package, int quad, const float virtual_xz[2], float* distances,
                                   size_t capacity);

/* The scene's triangles (index / 3 into the baked scene's index buffer) to draw around the user, ascending. Writes
 * at most `capacity` and returns how many there are (call with capacity 0 to size the buffer). */
size_t foldvr_triangles_near(const foldvr_package* package, int quad, const float virtual_xz[2], uint32_t* triangles, size_t capacity);
/* The same triangles, each with the home quad it is drawn from this frame (homes may be null). A triangle near
 * several parts of M (render parameter homes_per_frame, docs/method.md "Homes chosen per frame") has a vertex copy
 * per home (foldvr_triangle_homes, each prepared with foldvr_prepare_vertices from that home), and each frame draws
 * the copy of the home nearest the user along M plus off M; every other triangle has one home. */
size_t foldvr_triangles_near_with_homes(const foldvr_package* package, int quad, const float virtual_xz[2], uint32_t* triangles,
                                        int32_t* homes, size_t capacity);
/* The homes a triangle of the baked scene is drawn from, its home quad (the quad nearest its centroid) first; more
 * than one only with homes_per_frame. Writes at most `capacity` and returns how many there are (at most 4). */
size_t foldvr_triangle_homes(const foldvr_package* package, uint32_t triangle, int32_t* homes, size_t capacity);

/* The feature buffer TB around the user, to upload each frame as one RGBA32F layer of a 2D array texture (texel
 * (x, y) at row y): (density, p_max.x, p_max.z, 0). Set uFoldvrOrigin, uFoldvrOffset, uFoldvrTexelSize and
 * uFoldvrSize from foldvr_feature_window_info. */
typedef struct foldvr_feature_window_info {
    float origin_xz[2];
    int offset[2];
    float texel_size;
    int width, height;
    const float* rgba; /* width * height * 4 floats, valid until the next update */
} foldvr_feature_window_info;
foldvr_status foldvr_feature_window_create(const foldvr_package* package, foldvr_feature_window** out);
void foldvr_feature_window_destroy(foldvr_feature_window* window);
/* margin: metres beyond the geodesic radius (walls beside the floor drawn); 2 is a good default. */
foldvr_status foldvr_feature_window_update(foldvr_feature_window* window, const float virtual_xz[2], float margin);
foldvr_status foldvr_feature_window_get(const foldvr_feature_window* window, foldvr_feature_window_info* out);

/* The vertex program on the CPU (what the GLSL computes): the physical position of one vertex. */
foldvr_status foldvr_redirect_vertex(const foldvr_package* package, const foldvr_feature_window* window, const float virtual_xyz[3],
                                     const foldvr_vertex_attributes* attributes, float physical_xyz[3]);

/* GLSL 4.50 source of the refinement, to insert after the engine vertex shader's #version line: the uniforms
 * above, a sampler2DArray at binding 1, and vec2 foldvrRefine(vec2 p, vec2 mapped, vec2 localMaxMapped,
 * vec4 jacobian). */
const char* foldvr_redirection_glsl(void);

#ifdef __cplusplus
}
#endif

#endif /* FOLDVR_RUNTIME_H */
