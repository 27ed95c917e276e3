// Fuzz target: a redirection package, then what the runtime does with one: the Bezier map, mapping, tracking,
// the per-frame feature window and the per-vertex preparation.
#include "foldvr/loaded_package.h"
#include "foldvr/tracker.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
    return foldvr::fuzz::run("fuzz_package", [&] {
        const foldvr::LoadedPackage loaded(foldvr::decodePackage(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.fvrpkg"));
        const foldvr::QuadMesh& mesh = loaded.mesh();
        foldvr::Tracker tracker(mesh, loaded.map(), 0);
        foldvr::FeatureBuffer window;
        for (size_t f = 0; f < mesh.quadCount() && f < 8; ++f) {
            const glm::dvec2 c = mesh.centroid(int(f));
            const glm::dvec2 physical = loaded.mapPoint(c);
            (void)tracker.update(physical);
            (void)loaded.trianglesNear(int(f), c);
            loaded.featureWindow(c, 2.0, window);
            (void)loaded.prepareVertex(glm::vec3(c.x, 0.0, c.y), glm::vec2(0.0f), int(f));
        }
    });
}
