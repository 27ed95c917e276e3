#include "foldvr/runtime/errors.h"

namespace foldvr {

void throwCheckFailure(const char* condition, const char* file, int line, const std::string& message) {
    throw InternalError(std::string(file) + ":" + std::to_string(line) + ": check failed (" + condition + "): " + message);
}

}  // namespace foldvr
