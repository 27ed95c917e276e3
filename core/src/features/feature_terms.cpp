// The bake's kept terms (feature_terms.h): recombination and the file.
#include "foldvr/core/features/feature_terms.h"

#include <bit>
#include <cstring>

#include "foldvr/core/project/atomic_file.h"
#include "foldvr/core/scene/atlas.h"
#include "foldvr/runtime/binary_io.h"
#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

constexpr char kMagic[8] = {'F', 'O', 'L', 'D', 'V', 'R', 'F', 'T'};
constexpr size_t kFingerprintSize = 16;  // hex digits of a 64-bit FNV-1a

template <class T> void put(std::string& out, T value) { out.append(reinterpret_cast<const char*>(&value), sizeof value); }

// Bounds-checked reads: every count comes from the file, so each is checked against what is left before use.
class Reader {
public:
    Reader(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}
    template <class T> T get() {
        need(sizeof(T));
        T value;
        std::memcpy(&value, bytes_.data() + at_, sizeof value);
        at_ += sizeof value;
        return value;
    }
    void read(void* out, size_t size) {
        need(size);
        if (size) std::memcpy(out, bytes_.data() + at_, size);
        at_ += size;
    }
    size_t left() const { return bytes_.size() - at_; }

private:
    void need(size_t size) const {
        if (size > bytes_.size() - at_) throw InputError(path_, "feature terms are truncated (bake again)");
    }
    const std::string& bytes_;
    const std::string& path_;
    size_t at_ = 0;
};

}  // namespace

FeatureTerms FeatureTerms::forAtlas(const Atlas& atlas, size_t nonEmptyTexels) {
    FeatureTerms t;
    t.seen.assign(nonEmptyTexels, 0);
    t.maxSalience.assign(nonEmptyTexels, std::array<float, 8>{});
    t.pageSize = std::uint32_t(atlas.pageSize);
    t.pageCount = std::uint32_t(atlas.pageCount);
    t.usedTexels = atlas.usedTexels;
    t.chartCount = atlas.chartCount;
    return t;
}

bool FeatureTerms::matchesAtlas(const Atlas& atlas) const {
    return pageSize == std::uint32_t(atlas.pageSize) && pageCount == std::uint32_t(atlas.pageCount) && usedTexels == atlas.usedTexels &&
           chartCount == atlas.chartCount;
}

size_t FeatureTerms::memoryBytes() const {
    return seen.capacity() + maxSalience.capacity() * sizeof(maxSalience[0]) + viewpoints.capacity() * sizeof(glm::dvec3);
}

std::vector<float> combineFeatureTerms(const FeatureTerms& terms, const std::vector<float>& detail, const BakeParameters& p) {
    FOLDVR_CHECK(detail.size() == terms.seen.size(), "feature terms and geometric detail of different atlases");
    float structure[8];
    for (int c = 0; c < 8; ++c) structure[c] = structureFactor(p, c & 1, (c >> 1) & 1, (c >> 2) & 1);
    const float w6 = float(p.detailWeight);
    std::vector<float> f(terms.seen.size(), 0.0f);
    for (size_t i = 0; i < f.size(); ++i) {
        float best = 0.0f;  // what the bake's f starts from
        for (std::uint8_t bits = terms.seen[i]; bits; bits &= std::uint8_t(bits - 1)) {
            const int c = std::countr_zero(unsigned(bits));
            best = std::max(best, viewFeature(salienceFactor(p, terms.maxSalience[i][size_t(c)]), structure[c], w6, detail[i]));
        }
        f[i] = best;
    }
    return f;
}

void saveFeatureTerms(const std::string& path, const FeatureTerms& terms) {
    FOLDVR_CHECK(terms.layerFingerprint.size() == kFingerprintSize, "feature terms without a layer fingerprint");
    std::string bytes(kMagic, 8);
    put(bytes, kFeatureTermsFormatVersion);
    bytes += terms.layerFingerprint;
    put(bytes, terms.pageSize);
    put(bytes, terms.pageCount);
    put(bytes, terms.usedTexels);
    put(bytes, terms.chartCount);
    put(bytes, std::uint64_t(terms.viewpoints.size()));
    for (const glm::dvec3& v : terms.viewpoints) bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
    put(bytes, std::uint64_t(terms.seen.size()));
    bytes.append(reinterpret_cast<const char*>(terms.seen.data()), terms.seen.size());
    for (size_t i = 0; i < terms.seen.size(); ++i)
        for (int c = 1; c < 8; ++c)
            if (terms.seen[i] & (1u << c)) put(bytes, terms.maxSalience[i][size_t(c)]);
    put(bytes, fnv1a64(bytes.data(), bytes.size()));
    writeFileAtomically(path, bytes);
}

FeatureTerms loadFeatureTerms(const std::string& path) { return decodeFeatureTerms(readWholeFile(path), path); }

FeatureTerms decodeFeatureTerms(const std::string& bytes, const std::string& path) {
    if (bytes.size() < 8 + 4 + kFingerprintSize + 8 || std::memcmp(bytes.data(), kMagic, 8) != 0)
        throw InputError(path, "not FoldVR feature terms (bad header)");
    std::uint64_t stored = 0;
    std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
    if (stored != fnv1a64(bytes.data(), bytes.size() - 8)) throw InputError(path, "feature terms checksum mismatch (the file is corrupt); bake again");
    const std::string body = bytes.substr(0, bytes.size() - 8);
    Reader in(body, path);
    char magic[8];
    in.read(magic, 8);
    const auto version = in.get<std::uint32_t>();
    if (version != kFeatureTermsFormatVersion)
        throw InputError(path, "feature terms version " + std::to_string(version) + " is not supported (expected " +
                                   std::to_string(kFeatureTermsFormatVersion) + "); bake again");
    FeatureTerms t;
    t.layerFingerprint.resize(kFingerprintSize);
    in.read(t.layerFingerprint.data(), kFingerprintSize);
    t.pageSize = in.get<std::uint32_t>();
    t.pageCount = in.get<std::uint32_t>();
    t.usedTexels = in.get<std::uint64_t>();
    t.chartCount = in.get<std::uint64_t>();
    const auto views = in.get<std::uint64_t>();
    if (views > in.left() / sizeof(glm::dvec3)) throw InputError(path, "feature terms are truncated (bake again)");
    t.viewpoints.resize(size_t(views));
    in.read(t.viewpoints.data(), t.viewpoints.size() * sizeof(glm::dvec3));
    const auto texels = in.get<std::uint64_t>();
    if (texels > in.left()) throw InputError(path, "feature terms are truncated (bake again)");
    t.seen.resize(size_t(texels));
    in.read(t.seen.data(), t.seen.size());
    t.maxSalience.assign(t.seen.size(), std::array<float, 8>{});
    for (size_t i = 0; i < t.seen.size(); ++i)
        for (int c = 1; c < 8; ++c)
            if (t.seen[i] & (1u << c)) t.maxSalience[i][size_t(c)] = in.get<float>();
    if (in.left() != 0) throw InputError(path, "feature terms have trailing data (bake again)");
    return t;
}

}  // namespace foldvr
