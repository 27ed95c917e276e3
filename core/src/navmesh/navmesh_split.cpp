// Every quad split in four (navmesh_autogen.h, quadsSplitInFour): one step of Catmull-Clark's topology with its
// vertex update off, which is exactly the linear split (edge midpoints, face centroids, corners kept).
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>

#include "foldvr/core/navmesh/navmesh_autogen.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

struct DoubleTraits : OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
};
using SplitMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

}  // namespace

RawPolygonMesh quadsSplitInFour(const RawPolygonMesh& mesh) {
    SplitMesh m;
    std::vector<SplitMesh::VertexHandle> handles;
    handles.reserve(mesh.vertices.size());
    for (const glm::dvec3& v : mesh.vertices) handles.push_back(m.add_vertex(SplitMesh::Point(v.x, v.y, v.z)));
    for (const std::vector<int>& face : mesh.faces) {
        FOLDVR_CHECK(face.size() == 4, "quads only");
        std::vector<SplitMesh::VertexHandle> corners;
        for (const int v : face) corners.push_back(handles.at(size_t(v)));
        FOLDVR_CHECK(m.add_face(corners).is_valid(), "a manifold quad mesh");
    }
    OpenMesh::Subdivider::Uniform::CatmullClarkT<SplitMesh> split;
    split.attach(m);
    split(1, false);  // one step, corners not moved: edge points are midpoints, face points centroids
    split.detach();
    RawPolygonMesh out;
    out.vertices.reserve(m.n_vertices());
    for (const SplitMesh::VertexHandle v : m.vertices()) {
        const SplitMesh::Point& p = m.point(v);
        out.vertices.emplace_back(p[0], p[1], p[2]);
    }
    out.faces.reserve(m.n_faces());
    for (const SplitMesh::FaceHandle f : m.faces()) {
        std::vector<int> face;
        for (const SplitMesh::VertexHandle v : m.fv_range(f)) face.push_back(v.idx());
        out.faces.push_back(std::move(face));
    }
    return out;
}

}  // namespace foldvr
