// Fuzz target: a navigation-mesh OBJ, then its validation and, when valid, the NavMesh and its plain QuadMesh.
#include "foldvr/core/navmesh/navmesh.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
    return foldvr::fuzz::run("fuzz_obj", [&] {
        foldvr::ObjLimits limits;
        limits.maxVertices = limits.maxFaces = 20'000;  // the limit path, within a fuzzer's time per input
        const foldvr::RawPolygonMesh raw = foldvr::parseObj(foldvr::fuzz::bytesOf(data, size), "fuzz.obj", limits);
        const foldvr::NavMesh mesh = foldvr::NavMesh::fromRaw(raw, "fuzz.obj");
        (void)mesh.quadMesh().neighbours(0);
        (void)mesh.locate(mesh.faceCentroid(0));
    });
}
