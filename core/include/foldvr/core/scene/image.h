#pragma once
// Plain CPU images (rows top to bottom) and PNG files. PNG writes are atomic.
#include <cstdint>
#include <string>
#include <vector>

namespace foldvr {

struct ImageRGBA8 {
    int width = 0, height = 0;
    std::vector<std::uint8_t> pixels;  // RGBA, 4 bytes a pixel
    ImageRGBA8() = default;
    ImageRGBA8(int w, int h) : width(w), height(h), pixels(size_t(w) * size_t(h) * 4, 0) {}
    std::uint8_t* at(int x, int y) { return &pixels[(size_t(y) * width + x) * 4]; }
    const std::uint8_t* at(int x, int y) const { return &pixels[(size_t(y) * width + x) * 4]; }
};

struct ImageFloat {
    int width = 0, height = 0;
    std::vector<float> pixels;
    ImageFloat() = default;
    ImageFloat(int w, int h, float fill = 0.0f) : width(w), height(h), pixels(size_t(w) * size_t(h), fill) {}
    float& at(int x, int y) { return pixels[size_t(y) * width + x]; }
    float at(int x, int y) const { return pixels[size_t(y) * width + x]; }
};

void writePng(const std::string& path, const ImageRGBA8& image);
// Linear depth in metres as a 16-bit grey PNG: value = depth in millimetres (0 = nothing there, saturates at 65.535 m).
void writeDepthPng(const std::string& path, const ImageFloat& depthMetres);
ImageRGBA8 readPng(const std::string& path);  // any image OpenCV reads; throws InputError

}  // namespace foldvr

namespace foldvr {

// A float layer as a colour image through the viridis colour map, lo -> dark blue, hi -> yellow (values outside
// are clamped).
ImageRGBA8 colourise(const ImageFloat& layer, float lo, float hi);
// Grey image of a layer in [lo, hi].
ImageRGBA8 greyscale(const ImageFloat& layer, float lo, float hi);

}  // namespace foldvr
