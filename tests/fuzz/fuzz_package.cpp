// Fuzz target: a redirection package, then what the runtime does with one: the Bezier map, mapping, tracking,
// the per-frame feature window and the per-vertex preparation. Each input is used as it is, and once more with
// its checksums recomputed (header and every section the table places inside the input), so that mutations also
// reach the section decoders behind the checksums.
#include <cstring>

#include "foldvr/runtime/binary_io.h"
#include "foldvr/runtime/loaded_package.h"
#include "foldvr/runtime/tracker.h"
#include "fuzz_support.h"

namespace {

// The container layout of package.h: 16 bytes of header, 32 per table entry (tag, 0, offset, size, checksum), then
// the header's checksum.
std::string withChecksumsFixed(std::string bytes) {
    if (bytes.size() < 16) return bytes;
    std::uint32_t count;
    std::memcpy(&count, bytes.data() + 12, 4);
    if (count > 64 || bytes.size() < 16 + 32 * size_t(count) + 8) return bytes;
    for (std::uint32_t i = 0; i < count; ++i) {
        char* entry = bytes.data() + 16 + 32 * size_t(i);
        std::uint64_t offset, size;
        std::memcpy(&offset, entry + 8, 8);
        std::memcpy(&size, entry + 16, 8);
        if (offset > bytes.size() || size > bytes.size() - offset) continue;
        const std::uint64_t checksum = foldvr::fnv1a64(bytes.data() + offset, size);
        std::memcpy(entry + 24, &checksum, 8);
    }
    const size_t head = 16 + 32 * size_t(count);
    const std::uint64_t checksum = foldvr::fnv1a64(bytes.data(), head);
    std::memcpy(bytes.data() + head, &checksum, 8);
    return bytes;
}

void play(const std::string& bytes, const char* name) {
    foldvr::fuzz::run("fuzz_package", [&] {
        const foldvr::LoadedPackage loaded(foldvr::decodePackage(bytes, name));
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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
    const std::string bytes = foldvr::fuzz::bytesOf(data, size);
    play(bytes, "fuzz.fvrpkg");
    play(withChecksumsFixed(bytes), "fuzz.fvrpkg (checksums fixed)");
    return 0;
}
