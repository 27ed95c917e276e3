#include "foldvr/core/project/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "foldvr/runtime/errors.h"

namespace foldvr {
namespace {

std::string systemError() { return std::strerror(errno); }

// fsync a file or folder by path; rename is durable only once the folder entry is flushed too.
void syncPath(const std::string& path, bool isDirectory) {
    int fd = ::open(path.c_str(), isDirectory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
    if (fd < 0) return;  // best effort for the folder; the file itself is checked by the caller
    ::fsync(fd);
    ::close(fd);
}

std::string temporaryPathFor(const std::string& path) {
    // The pid keeps two processes saving the same file from sharing a temporary.
    return path + ".tmp-" + std::to_string(::getpid());
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) throw InputError(path, "cannot save: folder " + folder.string() + " does not exist");

    const std::string temporary = temporaryPathFor(path);
    try {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(path, "cannot save: cannot create " + temporary + ": " + systemError());
        writer(out);
        out.flush();
        if (!out) throw InputError(path, "cannot save: write failed: " + systemError());
        out.close();
        int fd = ::open(temporary.c_str(), O_RDONLY);
        if (fd < 0 || ::fsync(fd) != 0) {
            if (fd >= 0) ::close(fd);
            throw InputError(path, "cannot save: fsync failed: " + systemError());
        }
        ::close(fd);
        if (std::rename(temporary.c_str(), path.c_str()) != 0)
            throw InputError(path, "cannot save: rename failed: " + systemError());
    } catch (...) {
        fs::remove(temporary, ec);
        throw;
    }
    syncPath(folder.string(), true);
}

void writeFileAtomically(const std::string& path, const std::string& bytes) {
    writeFileAtomically(path, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

std::string readWholeFile(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError(path, "cannot open: is a folder");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, std::string("cannot open: ") + systemError());
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw InputError(path, "read failed");
    return buffer.str();
}

}  // namespace foldvr
