#pragma once
// What a change of the feature weights needs from the bake, kept so that it needs no bake (docs/method.md "Tune
// and see"). f_v = (w1 S + w2)(w3 E + w4 L + w5 C) + w6 g, and the edge, line and corner layers E, L, C are binary
// per pixel, so a view sees a texel with one of 8 combinations c = E + 2 L + 4 C, and with every weight >= 0, f_v
// grows with S for a fixed c. So f = max over views of f_v = max over the combinations seen of f_v at the largest
// S seen with it, for any weights: each texel keeps that largest S per combination, and f is recombined from them
// exactly (the same float operations as the bake's own f), without rendering or projecting again. Adding views is
// a maximum too, so a mesh edit that only adds viewpoints bakes just those.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "foldvr/core/project/parameters.h"

namespace foldvr {

struct Atlas;

inline constexpr std::uint32_t kFeatureTermsFormatVersion = 1;

// f_v = (w1 S + w2)(w3 E + w4 L + w5 C) + w6 g (paper Eq. 1; docs/pipeline.md "Step 1"), in the pieces the bake and
// the recombination share: the salience factor and the structure factor (each rounded to float, as the per-pixel
// images keep them), and their combination with g, in float.
inline float salienceFactor(const BakeParameters& p, double s) { return float(p.salienceWeight * s + p.salienceOffset); }
inline float structureFactor(const BakeParameters& p, double e, double l, double c) { return float(p.edgeWeight * e + p.lineWeight * l + p.cornerWeight * c); }
inline float viewFeature(float salience, float structure, float w6, float detail) { return salience * structure + w6 * detail; }

struct FeatureTerms {
    // Per non-empty atlas texel, in atlas order: bit c set when some view saw it with combination c, and the
    // largest salience S of those views (meaningless where the bit is clear; S does not enter f for c = 0).
    std::vector<std::uint8_t> seen;
    std::vector<std::array<float, 8>> maxSalience;
    std::vector<glm::dvec3> viewpoints;  // the views folded in, in the order they were baked
    std::string layerFingerprint;        // of the scene and the layer settings (layerFingerprint in derived_results.h)
    // The atlas they belong to (its shape, as feature_map.bin records it).
    std::uint32_t pageSize = 0, pageCount = 0;
    std::uint64_t usedTexels = 0, chartCount = 0;

    // Empty terms for the non-empty texels of `atlas`.
    static FeatureTerms forAtlas(const Atlas& atlas, size_t nonEmptyTexels);
    bool matchesAtlas(const Atlas& atlas) const;
    // A view saw non-empty texel i with combination `combination` and salience s.
    void add(size_t i, int combination, float s) {
        const std::uint8_t bit = std::uint8_t(1u << combination);
        if (!(seen[i] & bit) || s > maxSalience[i][size_t(combination)]) maxSalience[i][size_t(combination)] = s;
        seen[i] |= bit;
    }
    // Bytes held in memory.
    size_t memoryBytes() const;
};

// The combination of a pixel's E, L and C (each 0 or 1; above one half counts as 1).
inline int featureCombination(float e, float l, float c) { return (e > 0.5f ? 1 : 0) + (l > 0.5f ? 2 : 0) + (c > 0.5f ? 4 : 0); }

// f per non-empty texel (before the chart blur) for the weights of `parameters`: the bake's f exactly. `detail`: g
// of each non-empty texel; a texel no view saw gets 0.
std::vector<float> combineFeatureTerms(const FeatureTerms& terms, const std::vector<float>& detail, const BakeParameters& parameters);

// "<project>.d/feature_terms.bin" (docs/formats.md): written atomically; the masks, then S only for the
// combinations seen other than c = 0, so a texel costs 1 byte plus 4 per structure combination seen.
void saveFeatureTerms(const std::string& path, const FeatureTerms& terms);
// Throws InputError naming the file for a missing, truncated, corrupt (checksum) or wrong-version file.
FeatureTerms loadFeatureTerms(const std::string& path);
FeatureTerms decodeFeatureTerms(const std::string& bytes, const std::string& path);

}  // namespace foldvr
