#pragma once
// Little-endian binary records for FoldVR's own files (the feature map, the package): a writer, a reader that
// checks every length against the bytes left before it reads or allocates (so a truncated or hostile file is an
// InputError, never an overrun or a huge allocation), and the FNV-1a checksum they carry.
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "foldvr/runtime/errors.h"

namespace foldvr {

static_assert(std::endian::native == std::endian::little, "FoldVR's binary files are little-endian");

// 64-bit FNV-1a: tiny and stable across platforms; detects corruption, not tampering.
inline std::uint64_t fnv1a64(const void* data, size_t size) {
    std::uint64_t h = 1469598103934665603ull;
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) {
        h ^= bytes[i];
        h *= 1099511628211ull;
    }
    return h;
}

class ByteWriter {
public:
    template <class T> void put(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
    }
    template <class T> void putArray(const std::vector<T>& values) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    }
    void putBytes(std::string_view bytes) { bytes_.append(bytes); }
    const std::string& bytes() const { return bytes_; }
    std::string take() { return std::move(bytes_); }

private:
    std::string bytes_;
};

class ByteReader {
public:
    // `source` names the file (and the part of it) in error messages.
    ByteReader(std::string_view bytes, std::string source) : bytes_(bytes), source_(std::move(source)) {}
    template <class T> T get() {
        static_assert(std::is_trivially_copyable_v<T>);
        need(sizeof(T), "a field");
        T value;
        std::memcpy(&value, bytes_.data() + at_, sizeof value);
        at_ += sizeof value;
        return value;
    }
    // `count` elements; the count comes from the file, so it is checked against what is left first.
    template <class T> std::vector<T> getArray(std::uint64_t count, const char* what) {
        static_assert(std::is_trivially_copyable_v<T>);
        if (count > remaining() / sizeof(T))
            throw InputError(source_, std::string("truncated or corrupt: ") + what + " declares " + std::to_string(count) +
                                          " entries but only " + std::to_string(remaining()) + " bytes are left");
        std::vector<T> values(static_cast<size_t>(count));
        if (count > 0) std::memcpy(values.data(), bytes_.data() + at_, size_t(count) * sizeof(T));
        at_ += size_t(count) * sizeof(T);
        return values;
    }
    std::string_view getBytes(size_t count, const char* what) {
        need(count, what);
        const std::string_view out = bytes_.substr(at_, count);
        at_ += count;
        return out;
    }
    size_t remaining() const { return bytes_.size() - at_; }
    size_t position() const { return at_; }
    // Throws unless every byte was read: trailing bytes mean a different layout than the reader expects.
    void expectEnd() const {
        if (remaining() != 0) throw InputError(source_, "corrupt: " + std::to_string(remaining()) + " unexpected bytes at the end");
    }
    const std::string& source() const { return source_; }

private:
    void need(size_t count, const char* what) const {
        if (count > remaining()) throw InputError(source_, std::string("truncated: ") + what + " runs past the end");
    }
    std::string_view bytes_;
    std::string source_;
    size_t at_ = 0;
};

}  // namespace foldvr
