// Salience S of one view: the Itti-Koch-Niebur (1998) model from OpenCV primitives.
//
// Intensity I = (r+g+b)/3 and the opponency maps RG = R - G, BY = B - Y of the broadly tuned channels go through one
// Gaussian pyramid (pyrDown is linear, so the pyramid of R - G equals the difference of the R and G pyramids);
// orientation maps are Gabor responses of the intensity levels. Feature maps are across-scale differences
// |X(c) - X(s)| for c in {2, 3, 4}, s = c + {3, 4}; each is normalised by N and summed into a conspicuity map at
// level 4; S = (N(I) + N(C) + N(O)) / 3, upsampled to the input size.
//
// Small images: the pyramid stops at the last level that is at least 1 px on its short side, so a 256 px view has
// all 9 levels, a 64 px view levels 0..6. Centre-surround pairs whose surround level does not exist are skipped
// (64 px keeps (2,5), (2,6), (3,6)); the conspicuity level is min(4, last centre level used). With no pair at all
// (short side below 32 px) the salience is zero.
//
// Measured (Release, fastest of 20 runs on the shared 2-core build machine, FeatureLayers.DISABLED_Timing), 256x256:
// 1.8 ms for a plain room corner, 2.1 ms tiled, 4.4 ms for uniform noise.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "foldvr/core/features/feature_layers.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

constexpr int kPyramidLevels = 9;                    // levels 0 (input) .. 8 (1/256 scale), Itti 1998
constexpr std::array<int, 3> kCentreLevels{2, 3, 4}; // Itti 1998
constexpr std::array<int, 2> kSurroundOffsets{3, 4}; // s = c + delta, Itti 1998
constexpr int kConspicuityLevel = 4;                 // feature maps are summed at this level, Itti 1998
constexpr double kNormalisedMax = 1.0;               // M of the operator N: maps are scaled to [0, M]
// Only maxima above this fraction of M count in N: the ripples of near-empty maps would otherwise dominate the mean
// and no map would ever be suppressed (the 10 % of Walther's SaliencyToolbox).
constexpr double kLocalMaximumFraction = 0.1;
// Below this range (in units of the input's full intensity, i.e. 1/40 of an 8-bit grey level) a map is flat:
// float rounding of pyrDown/resize on a uniform image must not be stretched into salience by N.
constexpr double kFlatRange = 1e-4;
// Itti 1998: hue is not perceivable at very low luminance, so r, g, b are normalised by I only where I exceeds
// this fraction of its maximum over the image; elsewhere the colour channels are zero.
constexpr float kHueLuminanceFraction = 0.1f;
// Gabor kernels at every pyramid level: odd-symmetric (zero response to uniform regions), wavelength 4 px so that
// one level responds to structure about a level's pixel pair wide, envelope sigma = half a wavelength, 9 px support
// (= +-2 sigma), round envelope (aspect 1).
constexpr int kGaborSize = 9;
constexpr double kGaborSigma = 2.0;
constexpr double kGaborWavelength = 4.0;
constexpr double kGaborAspect = 1.0;
constexpr double kGaborPhase = CV_PI / 2;
constexpr std::array<double, 4> kOrientationsDegrees{0.0, 45.0, 90.0, 135.0};

// Intensity, R - G and B - Y of Itti 1998 eq. 1-2 as one 3-channel float image (full intensity = 1).
cv::Mat intensityAndOpponency(const ImageRGBA8& colour) {
    const int w = colour.width, h = colour.height;
    cv::Mat out(h, w, CV_32FC3);
    float maxIntensity = 0.0f;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::uint8_t* p = colour.at(x, y);
            maxIntensity = std::max(maxIntensity, (float(p[0]) + float(p[1]) + float(p[2])) / (3.0f * 255.0f));
        }
    const float hueThreshold = kHueLuminanceFraction * maxIntensity;
    for (int y = 0; y < h; ++y) {
        cv::Vec3f* row = out.ptr<cv::Vec3f>(y);
        for (int x = 0; x < w; ++x) {
            const std::uint8_t* p = colour.at(x, y);
            const float r = p[0] / 255.0f, g = p[1] / 255.0f, b = p[2] / 255.0f;
            const float intensity = (r + g + b) / 3.0f;
            float rg = 0.0f, by = 0.0f;
            if (intensity > hueThreshold && intensity > 0.0f) {
                const float rn = r / intensity, gn = g / intensity, bn = b / intensity;
                // Broadly tuned channels, negative values set to zero (Itti 1998).
                const float R = std::max(0.0f, rn - (gn + bn) / 2);
                const float G = std::max(0.0f, gn - (rn + bn) / 2);
                const float B = std::max(0.0f, bn - (rn + gn) / 2);
                const float Y = std::max(0.0f, (rn + gn) / 2 - std::abs(rn - gn) / 2 - bn);
                rg = R - G;
                by = B - Y;
            }
            row[x] = cv::Vec3f(intensity, rg, by);
        }
    }
    return out;
}

// Levels 0..n-1, n <= kPyramidLevels, each at least 1 px on its short side.
std::vector<cv::Mat> gaussianPyramid(const cv::Mat& base) {
    std::vector<cv::Mat> levels{base};
    while (int(levels.size()) < kPyramidLevels && std::min(levels.back().cols, levels.back().rows) >= 2) {
        cv::Mat next;
        cv::pyrDown(levels.back(), next);
        levels.push_back(next);
    }
    return levels;
}

// The operator N: scale to [0, M], then weight by (M - mean of the other local maxima)^2, so that a map with one
// strong peak is promoted and a map with many comparable peaks is suppressed.
cv::Mat normaliseN(const cv::Mat& map) {
    double lo = 0, hi = 0;
    cv::minMaxLoc(map, &lo, &hi);
    if (hi - lo < kFlatRange) return cv::Mat::zeros(map.size(), CV_32F);
    cv::Mat scaled;
    map.convertTo(scaled, CV_32F, kNormalisedMax / (hi - lo), -lo * kNormalisedMax / (hi - lo));

    // Local maxima: pixels equal to their 3x3 neighbourhood's maximum; a plateau of them is one maximum.
    cv::Mat dilated;
    cv::dilate(scaled, dilated, cv::Mat());
    cv::Mat mask = (scaled >= dilated) & (scaled > kLocalMaximumFraction * kNormalisedMax);
    cv::Mat labels;
    const int count = cv::connectedComponents(mask, labels, 8, CV_32S);
    std::vector<float> peak(size_t(count), 0.0f);
    for (int y = 0; y < scaled.rows; ++y) {
        const float* v = scaled.ptr<float>(y);
        const int* l = labels.ptr<int>(y);
        for (int x = 0; x < scaled.cols; ++x)
            if (l[x] > 0) peak[size_t(l[x])] = std::max(peak[size_t(l[x])], v[x]);
    }
    // Label 0 is the background; the global maximum's plateau is the largest peak.
    std::vector<float> maxima(peak.begin() + 1, peak.end());
    std::sort(maxima.begin(), maxima.end());
    double weight = kNormalisedMax * kNormalisedMax;  // a single peak: nothing competes with it
    if (maxima.size() > 1) {
        double sum = 0;
        for (size_t i = 0; i + 1 < maxima.size(); ++i) sum += maxima[i];
        const double meanOthers = sum / double(maxima.size() - 1);
        weight = (kNormalisedMax - meanOthers) * (kNormalisedMax - meanOthers);
    }
    return scaled * weight;
}

// |centre - surround| with the surround map interpolated to the centre's size.
cv::Mat acrossScaleDifference(const cv::Mat& centre, const cv::Mat& surround) {
    cv::Mat up, diff;
    cv::resize(surround, up, centre.size(), 0, 0, cv::INTER_LINEAR);
    cv::absdiff(centre, up, diff);
    return diff;
}

// Adds `map` into `sum` (created on first use) at the conspicuity level's size.
void addAtLevel(cv::Mat& sum, const cv::Mat& map, cv::Size size) {
    cv::Mat resized;
    if (map.size() == size)
        resized = map;
    else
        cv::resize(map, resized, size, 0, 0, map.cols > size.width ? cv::INTER_AREA : cv::INTER_LINEAR);
    if (sum.empty())
        sum = resized.clone();
    else
        sum += resized;
}

struct ScalePair {
    int centre, surround;
};

}  // namespace

ImageFloat ittiKochSalience(const ImageRGBA8& colour) {
    FOLDVR_CHECK(colour.width > 0 && colour.height > 0, "salience of an empty image");
    ImageFloat result(colour.width, colour.height, 0.0f);

    std::vector<cv::Mat> pyramid = gaussianPyramid(intensityAndOpponency(colour));
    const int lastLevel = int(pyramid.size()) - 1;
    std::vector<ScalePair> pairs;
    for (int c : kCentreLevels)
        for (int delta : kSurroundOffsets)
            if (c + delta <= lastLevel) pairs.push_back({c, c + delta});
    if (pairs.empty()) return result;
    int lastCentre = 0;
    for (const ScalePair& p : pairs) lastCentre = std::max(lastCentre, p.centre);
    const int firstCentre = pairs.front().centre;
    const cv::Size sumSize = pyramid[size_t(std::min(kConspicuityLevel, lastCentre))].size();

    // Split the levels that take part into intensity, RG and BY.
    std::vector<std::array<cv::Mat, 3>> channels(pyramid.size());
    for (int level = firstCentre; level <= lastLevel; ++level) {
        std::vector<cv::Mat> split;
        cv::split(pyramid[size_t(level)], split);
        channels[size_t(level)] = {split[0], split[1], split[2]};
    }

    cv::Mat intensitySum, colourSum, orientationSum;
    for (const ScalePair& p : pairs) {
        const auto& c = channels[size_t(p.centre)];
        const auto& s = channels[size_t(p.surround)];
        addAtLevel(intensitySum, normaliseN(acrossScaleDifference(c[0], s[0])), sumSize);
        // Differences of the opponency maps (as in Walther's toolbox): read literally, Itti's |(R-G)(c) - (G-R)(s)|
        // adds the two maps and would make a uniformly red region salient.
        cv::Mat colourPair = normaliseN(acrossScaleDifference(c[1], s[1])) + normaliseN(acrossScaleDifference(c[2], s[2]));
        addAtLevel(colourSum, colourPair, sumSize);
    }

    for (double degrees : kOrientationsDegrees) {
        const cv::Mat kernel = cv::getGaborKernel(cv::Size(kGaborSize, kGaborSize), kGaborSigma,
                                                  degrees * CV_PI / 180.0, kGaborWavelength, kGaborAspect,
                                                  kGaborPhase, CV_32F);
        std::vector<cv::Mat> response(pyramid.size());
        for (int level = firstCentre; level <= lastLevel; ++level) {
            cv::Mat filtered;
            cv::filter2D(channels[size_t(level)][0], filtered, CV_32F, kernel);
            response[size_t(level)] = cv::abs(filtered);
        }
        cv::Mat thetaSum;
        for (const ScalePair& p : pairs)
            addAtLevel(thetaSum, normaliseN(acrossScaleDifference(response[size_t(p.centre)], response[size_t(p.surround)])),
                       sumSize);
        addAtLevel(orientationSum, normaliseN(thetaSum), sumSize);
    }

    const cv::Mat salience = (normaliseN(intensitySum) + normaliseN(colourSum) + normaliseN(orientationSum)) / 3.0;
    cv::Mat full;
    cv::resize(salience, full, cv::Size(colour.width, colour.height), 0, 0, cv::INTER_LINEAR);
    double lo = 0, hi = 0;
    cv::minMaxLoc(full, &lo, &hi);
    // Divide by the maximum rather than stretch from the minimum: zero keeps meaning "nothing stands out here".
    if (hi <= 0) return result;
    for (int y = 0; y < colour.height; ++y) {
        const float* row = full.ptr<float>(y);
        for (int x = 0; x < colour.width; ++x) result.at(x, y) = std::max(0.0f, float(row[x] / hi));
    }
    return result;
}

}  // namespace foldvr
