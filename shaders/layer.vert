#version 450 core
// Scene triangles (non-indexed) with each corner's atlas coordinates (u, v, page).
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inAtlas;

uniform mat4 uView;
uniform mat4 uProjection;

out vec3 vAtlas;

void main() {
    vAtlas = inAtlas;
    gl_Position = uProjection * (uView * vec4(inPosition, 1.0));
}
