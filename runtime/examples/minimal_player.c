/* A minimal use of the FoldVR runtime (docs/integration.md): open a package, then per frame track the user, choose
 * the triangles to draw, refresh the feature buffer and the fog's distances, as an engine would. Here the "user" walks 1 m from the
 * physical image of quad 0's centre toward the middle of the room, and each frame is printed instead of drawn.
 * Build: cc minimal_player.c $(pkg-config --cflags --libs foldvr-runtime)   (installed; docs/integration.md) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "foldvr_runtime.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: minimal_player PACKAGE\n");
        return 2;
    }
    foldvr_package* package = NULL;
    if (foldvr_package_open(argv[1], &package) != FOLDVR_OK) {
        fprintf(stderr, "minimal_player: %s\n", foldvr_last_error());
        return 1;
    }
    foldvr_render_parameters parameters;
    foldvr_package_render_parameters(package, &parameters);
    printf("package: %zu quads, %zu scene triangles, geodesic radius %.1f m, fog from %.1f to %.1f m\n",
           foldvr_package_quad_count(package), foldvr_package_triangle_count(package), parameters.geodesic_radius,
           parameters.fog_start, parameters.fog_end);

    /* Where the user starts: quad 0's centre, seen in the room. */
    float start_virtual[2], physical[2];
    foldvr_quad_centroid(package, 0, start_virtual);
    foldvr_map_point(package, start_virtual, physical);

    foldvr_tracker* tracker = NULL;
    foldvr_feature_window* window = NULL;
    if (foldvr_tracker_create(package, 0, &tracker) != FOLDVR_OK || foldvr_feature_window_create(package, &window) != FOLDVR_OK) {
        fprintf(stderr, "minimal_player: %s\n", foldvr_last_error());
        foldvr_package_close(package);
        return 1;
    }
    size_t capacity = foldvr_package_triangle_count(package);
    uint32_t* triangles = malloc((capacity > 0 ? capacity : 1) * sizeof *triangles);
    int32_t* homes = malloc((capacity > 0 ? capacity : 1) * sizeof *homes);
    const size_t quads = foldvr_package_quad_count(package);
    float* fog = malloc(4 * (quads > 0 ? quads : 1) * sizeof *fog); /* 4 corner distances per quad */
    /* Heading toward the room's middle; yaw 0 looks along -Z, counter-clockwise seen from above. */
    float middle[2] = {0.0f, 0.0f};
    for (int k = 0; k < 4; ++k) {
        middle[0] += 0.25f * parameters.space_xz[2 * k];
        middle[1] += 0.25f * parameters.space_xz[2 * k + 1];
    }
    float dx = middle[0] - physical[0], dz = middle[1] - physical[1];
    const float length = sqrtf(dx * dx + dz * dz);
    if (length > 0.0f) dx /= length, dz /= length;
    const float yaw = atan2f(-dx, -dz) * 57.29578f;
    const int rigid = foldvr_package_rigid_view(package);
    printf("rendering: %s\n", rigid ? "rigid view (draw the scene as it is from the virtual camera)" : "mapped into the room");
    for (int frame = 0; frame < 10; ++frame) {
        /* 1. Tracking: the physical pose -> the quad and the virtual pose. */
        foldvr_tracked_pose pose;
        foldvr_tracker_update(tracker, physical, yaw, &pose);
        if (rigid) {
            /* The rigid view: the engine's own camera, at the virtual position, looking along the view yaw; the
             * scene is drawn unmapped, whole, without the steps below. */
            float view_yaw = 0.0f;
            foldvr_tracker_view_yaw(tracker, yaw, &view_yaw); /* turned along the way the visitor walks */
            printf("frame %d: physical (%.3f, %.3f) -> quad %d virtual (%.3f, %.3f), camera yaw %.1f\n", frame, physical[0],
                   physical[1], pose.quad, pose.virtual_xz[0], pose.virtual_xz[1], view_yaw);
            physical[0] += 0.1f * dx;
            physical[1] += 0.1f * dz;
            continue;
        }
        /* 2. What to draw: the triangles homed within the geodesic radius, each from this frame's home (a triangle
         *    near several parts of M has a vertex copy per home, foldvr_triangle_homes). */
        const size_t count = foldvr_triangles_near_with_homes(package, pose.quad, pose.virtual_xz, triangles, homes, capacity);
        size_t fromAnotherHome = 0;
        for (size_t i = 0; i < count && i < capacity; ++i) {
            int32_t nearest = -1;
            foldvr_triangle_homes(package, triangles[i], &nearest, 1);
            if (homes[i] != nearest) ++fromAnotherHome;
        }
        /* 3. The feature buffer around the user, to upload for the vertex program. */
        foldvr_feature_window_info info;
        foldvr_feature_window_update(window, pose.virtual_xz, 2.0f);
        foldvr_feature_window_get(window, &info);
        /* 4. The fog: distances along M to every quad's corners, read per vertex by foldvrDistanceAlongMesh. */
        foldvr_fog_corner_distances(package, pose.quad, pose.virtual_xz, fog, quads);
        printf("frame %d: physical (%.3f, %.3f) -> quad %d virtual (%.3f, %.3f) yaw %.1f, %zu triangles (%zu from a home "
               "other than their nearest), TB %d x %d, quad 0 corner at %.2f m\n",
               frame, physical[0], physical[1], pose.quad, pose.virtual_xz[0], pose.virtual_xz[1], pose.virtual_yaw_degrees,
               count, fromAnotherHome, info.width, info.height, fog[0]);
        physical[0] += 0.1f * dx; /* 10 cm forward */
        physical[1] += 0.1f * dz;
    }
    free(fog);
    free(homes);
    free(triangles);
    foldvr_feature_window_destroy(window);
    foldvr_tracker_destroy(tracker);
    foldvr_package_close(package);
    return 0;
}
