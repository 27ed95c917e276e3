#pragma once
// Conservative view-frustum test of an axis-aligned box, for culling draws (SceneRenderer's clusters, the redirected
// renderer's unmapped batches): false only when all eight corners lie outside one clip plane, so a box it rejects
// has no point in view and drawing it would change no pixel.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace foldvr {

inline bool boxMayBeVisible(const glm::mat4& viewProjection, const glm::vec3& lo, const glm::vec3& hi) {
    glm::vec4 corner[8];
    for (int i = 0; i < 8; ++i)
        corner[i] = viewProjection * glm::vec4(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z, 1.0f);
    for (int axis = 0; axis < 3; ++axis)
        for (float sign : {-1.0f, 1.0f}) {
            bool allOutside = true;
            for (const glm::vec4& c : corner) allOutside = allOutside && sign * c[axis] > c.w;
            if (allOutside) return false;
        }
    return true;
}

}  // namespace foldvr
