#pragma once
// What every fuzz target shares (docs/robustness.md): the rule that bad input may only end in
// an InputError (or a warning). Anything else that escapes a loader (an InternalError from a FOLDVR_CHECK, a
// std::exception from a library) is a finding: the target aborts so that libFuzzer keeps the input.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "foldvr/runtime/errors.h"

namespace foldvr::fuzz {

template <class Body> int run(const char* target, Body&& body) {
    try {
        body();
    } catch (const InputError&) {
        // the expected way to refuse bad input
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: not an InputError: %s\n", target, e.what());
        std::abort();
    }
    return 0;
}

inline std::string bytesOf(const std::uint8_t* data, size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

}  // namespace foldvr::fuzz
