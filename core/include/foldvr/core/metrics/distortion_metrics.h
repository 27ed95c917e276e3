#pragma once
// Sorkine's distortion of a triangle under a map (docs/pipeline.md "Metrics", the paper's Eq. 7): with sigma_max and
// sigma_min the singular values of the triangle's affine map (from its own plane to the image triangle's plane),
// delta = max(sigma_max, 1 / sigma_min). 1 for a rigid motion; > 1 for any stretch or compression.
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace foldvr {

class NavMesh;

// The singular values of the affine map taking triangle (a, b, c) onto (a2, b2, c2), each within its own plane;
// false for a degenerate triangle or image (the values are then unset).
struct SingularValues {
    double largest = 0.0, smallest = 0.0;
};
bool affineSingularValues(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& a2,
                          const glm::dvec3& b2, const glm::dvec3& c2, SingularValues& out);

// Distortion of the triangle (a, b, c) mapped to (a2, b2, c2); infinity for a degenerate triangle or image.
double sorkineDistortion(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& a2,
                         const glm::dvec3& b2, const glm::dvec3& c2);

// The anisotropy (stretch) of the same map, sigma_max / sigma_min: 1 for any similarity (a rigid motion with a uniform
// scale), so it scores a change of shape and ignores a change of size, which Sorkine's measure mixes in; infinity
// for a degenerate triangle or image. Not one of the paper's measures: it separates the two effects in delta_v.
double stretchDistortion(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& a2,
                         const glm::dvec3& b2, const glm::dvec3& c2);

struct DistortionStatistics {
    double average = 0.0, maximum = 0.0;
    size_t triangles = 0;
    size_t degenerate = 0;  // triangles whose image (or source) has no area: left out of average and maximum
};

// Average and maximum of per-triangle distortions; infinite ones (degenerate) are counted apart and left out.
DistortionStatistics distortionStatistics(const std::vector<double>& values);
// The median (the mean of the two middle values for an even count); 0 for no values.
double median(std::vector<double> values);
// The q-quantile (q in [0, 1]), interpolated linearly between the sorted values' ranks; 0 for no values.
double quantile(std::vector<double> values, double q);

// delta_n (Table 4): every quad of M split along its diagonal 0-2 into two triangles, mapped to M' (`folded`: top
// view positions indexed like M's vertices).
DistortionStatistics navMeshDistortion(const NavMesh& navmesh, const std::vector<glm::dvec2>& folded);

}  // namespace foldvr
