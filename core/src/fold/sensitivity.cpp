// S_i for every mass: one ray-cast cube map per eye, eyes shared out over the machine's cores.
#include "foldvr/core/fold/sensitivity.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

#include "foldvr/core/project/context.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/core/scene/scene.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

// FoldParameters::sensitivityResolution's limits.
constexpr int kMinResolution = 8, kMaxResolution = 1024;

void validate(const SensitivityOptions& options) {
    if (options.resolution < kMinResolution || options.resolution > kMaxResolution)
        throw InputError("", "sensitivity resolution " + std::to_string(options.resolution) + " outside [" +
                                 std::to_string(kMinResolution) + ", " + std::to_string(kMaxResolution) + "]");
    if (!(options.nearPlane > 0.0) || !(options.farPlane > options.nearPlane))
        throw InputError("", "sensitivity near and far planes must satisfy 0 < near < far");
}

}  // namespace

std::vector<double> computeSensitivity(const SceneRayCaster& caster, const Atlas& atlas, const std::vector<float>& f,
                                       const std::vector<glm::dvec3>& eyes, const SensitivityOptions& options,
                                       Context& context) {
    validate(options);
    FOLDVR_CHECK(f.size() == atlas.texelTriangle.size(), "feature map does not match the atlas");
    const double texels = 6.0 * double(options.resolution) * double(options.resolution);
    std::vector<double> sensitivity(eyes.size(), 0.0);

    // Each eye is written by the one thread that took it, from a sum in a fixed pixel order: the result does not
    // depend on the thread count or the schedule. Eyes are handed out one at a time (an atomic counter) because
    // their cost varies with how much geometry each sees.
    std::atomic<size_t> next{0}, done{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto work = [&](bool reportProgress) {
        try {
            for (size_t i; !context.cancelRequested() && (i = next.fetch_add(1)) < eyes.size();) {
                sensitivity[i] = caster.cubeSumLayerTimesDepth(eyes[i], atlas, f, options) / texels;
                const size_t finished = done.fetch_add(1) + 1;
                // Context is not thread-safe: only the calling thread reports.
                if (reportProgress) context.progress("sensitivity", finished, eyes.size());
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(failureMutex);
            if (!failure) failure = std::current_exception();
            next = eyes.size();  // stop the others
        }
    };
    const size_t workers = std::min<size_t>(std::max(1u, std::thread::hardware_concurrency()), eyes.size());
    std::vector<std::thread> pool;
    for (size_t w = 1; w < workers; ++w) pool.emplace_back(work, false);
    work(true);
    for (std::thread& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    context.throwIfCancelled();
    context.progress("sensitivity", eyes.size(), eyes.size());
    return sensitivity;
}

std::vector<double> computeSensitivity(const Scene& scene, const Atlas& atlas, const std::vector<float>& f,
                                       const std::vector<glm::dvec3>& eyes, const SensitivityOptions& options,
                                       Context& context) {
    validate(options);  // before the BVH build, which is the slow part for few eyes
    const SceneRayCaster caster(scene);
    return computeSensitivity(caster, atlas, f, eyes, options, context);
}

}  // namespace foldvr
