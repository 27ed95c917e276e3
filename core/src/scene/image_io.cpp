#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "foldvr/core/project/atomic_file.h"
#include "foldvr/core/scene/image.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

void writeEncoded(const std::string& path, const cv::Mat& mat) {
    std::vector<uchar> bytes;
    if (!cv::imencode(".png", mat, bytes)) throw InputError(path, "PNG encoding failed");
    writeFileAtomically(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace

void writePng(const std::string& path, const ImageRGBA8& image) {
    cv::Mat rgba(image.height, image.width, CV_8UC4, const_cast<std::uint8_t*>(image.pixels.data()));
    cv::Mat bgra;
    cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
    writeEncoded(path, bgra);
}

void writeDepthPng(const std::string& path, const ImageFloat& depth) {
    cv::Mat mm(depth.height, depth.width, CV_16UC1);
    for (int y = 0; y < depth.height; ++y)
        for (int x = 0; x < depth.width; ++x) {
            const float d = depth.at(x, y);
            mm.at<std::uint16_t>(y, x) = std::isfinite(d) && d > 0 ? std::uint16_t(std::min(65535.0f, std::round(d * 1000.0f))) : 0;
        }
    writeEncoded(path, mm);
}

ImageRGBA8 readPng(const std::string& path) {
    const std::string bytes = readWholeFile(path);
    cv::Mat bgra = cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())), cv::IMREAD_UNCHANGED);
    if (bgra.empty()) throw InputError(path, "not a readable image");
    if (bgra.depth() != CV_8U) bgra.convertTo(bgra, CV_8U, 1.0 / 257.0);
    cv::Mat rgba;
    if (bgra.channels() == 1) cv::cvtColor(bgra, rgba, cv::COLOR_GRAY2RGBA);
    else if (bgra.channels() == 3) cv::cvtColor(bgra, rgba, cv::COLOR_BGR2RGBA);
    else cv::cvtColor(bgra, rgba, cv::COLOR_BGRA2RGBA);
    ImageRGBA8 out(rgba.cols, rgba.rows);
    std::copy(rgba.datastart, rgba.dataend, out.pixels.begin());
    return out;
}

}  // namespace foldvr

namespace foldvr {
namespace {

cv::Mat toByteImage(const ImageFloat& layer, float lo, float hi) {
    cv::Mat bytes(layer.height, layer.width, CV_8UC1);
    const float scale = hi > lo ? 255.0f / (hi - lo) : 0.0f;
    for (int y = 0; y < layer.height; ++y)
        for (int x = 0; x < layer.width; ++x)
            bytes.at<std::uint8_t>(y, x) = std::uint8_t(std::clamp((layer.at(x, y) - lo) * scale, 0.0f, 255.0f));
    return bytes;
}

ImageRGBA8 fromBgr(const cv::Mat& bgr) {
    cv::Mat rgba;
    cv::cvtColor(bgr, rgba, bgr.channels() == 1 ? cv::COLOR_GRAY2RGBA : cv::COLOR_BGR2RGBA);
    ImageRGBA8 out(rgba.cols, rgba.rows);
    std::copy(rgba.datastart, rgba.dataend, out.pixels.begin());
    return out;
}

}  // namespace

ImageRGBA8 colourise(const ImageFloat& layer, float lo, float hi) {
    cv::Mat bgr;
    cv::applyColorMap(toByteImage(layer, lo, hi), bgr, cv::COLORMAP_VIRIDIS);
    return fromBgr(bgr);
}

ImageRGBA8 greyscale(const ImageFloat& layer, float lo, float hi) { return fromBgr(toByteImage(layer, lo, hi)); }

}  // namespace foldvr
