#pragma once
// A small command-line parser: each subcommand declares its options, so an unknown option or a missing value is a
// usage error (exit code 2), distinct from an input error (exit code 1).
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace foldvr::cli {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct OptionSpec {
    std::string name;   // without the leading "--"
    bool takesValue;
};

class Arguments {
public:
    // Parses argv[first..]; throws UsageError on an undeclared option or a missing value.
    Arguments(int argc, char** argv, int first, const std::vector<OptionSpec>& spec);
    const std::vector<std::string>& positional() const { return positional_; }
    bool flag(const std::string& name) const { return flags_.count(name) > 0; }
    std::optional<std::string> value(const std::string& name) const;
    std::string required(const std::string& name) const;

    // Typed values; malformed text is a UsageError naming the option.
    std::optional<double> number(const std::string& name) const;
    std::optional<glm::dvec3> vector3(const std::string& name) const;      // "x,y,z"
    std::optional<std::pair<int, int>> size(const std::string& name) const; // "WxH"

private:
    std::vector<std::string> positional_;
    std::set<std::string> flags_;
    std::map<std::string, std::string> values_;
};

// How many positional arguments a subcommand takes (`max` SIZE_MAX: any number from `min`).
struct PositionalCount {
    size_t min = 1, max = 1;
};

// The preamble of every subcommand: its options (--help is added), `help` printed when --help is given (then nullopt:
// the command returns 0), and "COMMAND needs exactly one WHAT" (or "at least one", "at most one") as a UsageError
// for a number of positional arguments outside `count`.
std::optional<Arguments> parseSubcommand(int argc, char** argv, const std::string& command, const std::string& what,
                                         std::vector<OptionSpec> options, const char* help, PositionalCount count = {});

}  // namespace foldvr::cli
