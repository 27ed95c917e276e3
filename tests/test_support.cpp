#include "test_support.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace foldvr::test {
namespace {

// The editor keeps its recent-projects list in the user's configuration folder: tests, and the foldvr processes they
// start (which inherit the environment), use one of their own.
const bool kPrivateConfiguration = [] {
    const auto dir = std::filesystem::temp_directory_path() / "foldvr-tests" / "config";
    setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
    return true;
}();

}  // namespace

std::filesystem::path dataPath(const std::string& relative) { return std::filesystem::path(FOLDVR_TEST_DATA_DIR) / relative; }

std::filesystem::path sourcePath(const std::string& relative) { return std::filesystem::path(FOLDVR_SOURCE_DIR) / relative; }

std::filesystem::path sharedScenePath(const std::string& name) {
    auto p = std::filesystem::path(FOLDVR_SOURCE_DIR) / ".." / "shared" / "scenes" / name;
    return std::filesystem::exists(p) ? p : std::filesystem::path();
}

std::filesystem::path scratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "unnamed";
    for (char& c : name)
        if (c == '/') c = '_';
    auto dir = std::filesystem::temp_directory_path() / "foldvr-tests" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeFile(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

}  // namespace foldvr::test
