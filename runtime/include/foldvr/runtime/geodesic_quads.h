#pragma once
// The quads drawn around the user (paper Sect. 3.4): those within a geodesic radius along M, so that parts of the
// folding that overlap in P never show through each other. Runtime library (glm and std only).
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace foldvr {

class QuadMesh;

// Distances along M from `start` (a point of `startQuad`) to every quad's centroid: shortest paths through face
// adjacency, centroid to centroid. +infinity beyond `radius` (the start quad always has its distance).
std::vector<double> geodesicQuadDistances(const QuadMesh& mesh, int startQuad, glm::dvec2 start, double radius);
// Quads of M whose centroid lies within `radius` metres of `start` measured along M (geodesicQuadDistances),
// starting from `startQuad`; ascending. The faces drawn around the user.
std::vector<int> quadsWithinGeodesicRadius(const QuadMesh& mesh, int startQuad, glm::dvec2 start, double radius);

// Distances along M from `start` (a point of startQuad) to M's vertices: Dijkstra over the quads' edges and both
// diagonals (at most 8 % longer than the straight line across a grid of squares), from startQuad's corners.
// Vertices farther than `radius` are +infinity. What the fog reads per frame (fogCornerDistances).
std::vector<double> geodesicVertexDistances(const QuadMesh& mesh, int startQuad, glm::dvec2 start, double radius);

// The median over M's quads of the longer diagonal: how far a distance interpolated across one quad from its
// corners may run past the true one (the fog band's margin, the occlusion's slack).
double medianQuadDiagonal(const QuadMesh& mesh);

// The fog band along M (docs/method.md "Draw radius and fog"): a face is clear before `start` metres and all fog
// from `end`. `end` lies one median quad diagonal inside the geodesic radius, so the corners a cut quad shares with
// a drawn one are all fog already: what the radius cuts has faded. start == end: no fog.
struct FogBand {
    double start = 0.0, end = 0.0;
};
FogBand fogBand(const QuadMesh& mesh, double geodesicRadius, double fogDistance);
// 0 clear, 1 all fog: smoothstep over the band (the GLSL foldvrFog).
double fogFactor(double distanceAlongMesh, const FogBand& band);
// Per quad, the distances of its 4 corners (faceVertices order) from geodesicVertexDistances, capped at `cap`
// (so that a corner out of reach reads as all fog, not infinity, in a shader).
std::vector<glm::vec4> fogCornerDistances(const QuadMesh& mesh, const std::vector<double>& vertexDistances, double cap);
// The fog's per-frame input around a user at `start` in `startQuad`: fogCornerDistances of the vertex distances
// (measured to twice the radius), capped at the band's end. What the editor, `walk` and the C API upload.
std::vector<glm::vec4> fogCornerDistancesAround(const QuadMesh& mesh, int startQuad, glm::dvec2 start, double geodesicRadius,
                                                const FogBand& band);
// Per quad, the distance along M from `start` to its nearest corner (geodesicVertexDistances within `radius`,
// +infinity beyond): the first term of the key chooseHomes compares (docs/method.md "Homes chosen per frame").
std::vector<float> homeDistancesAround(const QuadMesh& mesh, int startQuad, glm::dvec2 start, double radius);
// The same from vertex distances already measured to `radius` or farther (one Dijkstra for the fog and the homes).
std::vector<float> homeDistances(const QuadMesh& mesh, const std::vector<double>& vertexDistances, double radius);

}  // namespace foldvr
