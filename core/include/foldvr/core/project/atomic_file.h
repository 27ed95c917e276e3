#pragma once
// Crash-safe file writes: the bytes go to a temporary file in the same folder, are flushed and fsync'ed, and only
// then renamed over the target. A failed or interrupted save leaves the previous file as it was.
#include <functional>
#include <ostream>
#include <string>

namespace foldvr {

// Writes `bytes` to `path` atomically; throws InputError(path, reason) on failure.
void writeFileAtomically(const std::string& path, const std::string& bytes);

// Streams into the temporary file through `writer`; if the writer throws, the temporary file is removed, the target
// is untouched, and the exception propagates.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer);

// Reads a whole file; throws InputError(path, "cannot open: <reason>") when it cannot.
std::string readWholeFile(const std::string& path);

}  // namespace foldvr
