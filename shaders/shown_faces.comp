#version 450 core
// Marks the scene triangles the conventional frame shows (docs/method.md "Which faces a pixel shows"): one invocation
// per pixel of the face-id image of the virtual camera's pass (RedirectedRenderer draws it unmapped); id 0 is no
// face. The pieces and copies of a triangle share it (RedirectedScene::sourceTriangle), so the redirected pass draws
// them all.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, r32ui) readonly uniform uimage2D uFaceIds;
layout(std430, binding = 2) readonly buffer FoldvrSourceTriangle { uint foldvrSourceTriangle[]; };
layout(std430, binding = 3) buffer FoldvrShownTriangle { uint foldvrShownTriangle[]; };

void main() {
    const ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, imageSize(uFaceIds)))) return;
    const uint id = imageLoad(uFaceIds, pixel).x;
    if (id != 0u) foldvrShownTriangle[foldvrSourceTriangle[id - 1u]] = 1u;  // same value from every writer: no race
}
