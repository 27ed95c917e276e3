#version 450 core
// The raw value of one feature-map layer (atlas texture array: a layer per page) plus a coverage flag.
in vec3 vAtlas;

layout(binding = 0) uniform sampler2DArray uLayer;

layout(location = 0) out float outValue;
layout(location = 1) out float outCoverage;

void main() {
    // Every corner of a triangle lies on the same page; round the interpolated page to absorb round-off.
    outValue = texture(uLayer, vec3(vAtlas.xy, floor(vAtlas.z + 0.5))).r;
    outCoverage = 1.0;
}
