#pragma once
// The Context the core loaders' fuzz targets pass: warnings are expected and dropped.
#include <string>

#include "foldvr/core/project/context.h"

namespace foldvr::fuzz {

class SilentContext : public Context {
public:
    void log(LogLevel, const std::string&) override {}
};

}  // namespace foldvr::fuzz
