#include "cli/arguments.h"

#include <cstdio>

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace foldvr::cli {
namespace {

double parseNumber(const std::string& text, const std::string& option) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || !end || *end != '\0' || !std::isfinite(v)) throw UsageError("--" + option + ": '" + text + "' is not a number");
    return v;
}

}  // namespace

Arguments::Arguments(int argc, char** argv, int first, const std::vector<OptionSpec>& spec) {
    for (int i = first; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg.rfind("--", 0) != 0 || arg == "--") {
            positional_.push_back(arg);
            continue;
        }
        std::string name = arg.substr(2), inlineValue;
        bool hasInline = false;
        if (auto eq = name.find('='); eq != std::string::npos) {
            inlineValue = name.substr(eq + 1);
            name = name.substr(0, eq);
            hasInline = true;
        }
        const OptionSpec* found = nullptr;
        for (const OptionSpec& s : spec)
            if (s.name == name) found = &s;
        if (!found) throw UsageError("unknown option --" + name);
        if (!found->takesValue) {
            if (hasInline) throw UsageError("--" + name + " takes no value");
            flags_.insert(name);
            continue;
        }
        if (hasInline) {
            values_[name] = inlineValue;
        } else {
            if (i + 1 >= argc) throw UsageError("--" + name + " needs a value");
            values_[name] = argv[++i];
        }
    }
}

std::optional<std::string> Arguments::value(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

std::string Arguments::required(const std::string& name) const {
    auto v = value(name);
    if (!v) throw UsageError("--" + name + " is required");
    return *v;
}

std::optional<double> Arguments::number(const std::string& name) const {
    auto v = value(name);
    if (!v) return std::nullopt;
    return parseNumber(*v, name);
}

std::optional<glm::dvec3> Arguments::vector3(const std::string& name) const {
    auto v = value(name);
    if (!v) return std::nullopt;
    std::vector<double> parts;
    std::stringstream in(*v);
    std::string part;
    while (std::getline(in, part, ',')) parts.push_back(parseNumber(part, name));
    if (parts.size() != 3) throw UsageError("--" + name + ": expected x,y,z, got '" + *v + "'");
    return glm::dvec3(parts[0], parts[1], parts[2]);
}

std::optional<std::pair<int, int>> Arguments::size(const std::string& name) const {
    auto v = value(name);
    if (!v) return std::nullopt;
    const auto x = v->find('x');
    if (x == std::string::npos) throw UsageError("--" + name + ": expected WxH, got '" + *v + "'");
    const double w = parseNumber(v->substr(0, x), name), h = parseNumber(v->substr(x + 1), name);
    if (w < 1 || h < 1 || w > 16384 || h > 16384 || w != std::floor(w) || h != std::floor(h))
        throw UsageError("--" + name + ": width and height must be whole numbers from 1 to 16384");
    return std::make_pair(int(w), int(h));
}

std::optional<Arguments> parseSubcommand(int argc, char** argv, const std::string& command, const std::string& what,
                                         std::vector<OptionSpec> options, const char* help, PositionalCount count) {
    options.insert(options.begin(), {"help", false});
    Arguments args(argc, argv, 1, options);
    if (args.flag("help")) {
        std::fputs(help, stdout);
        return std::nullopt;
    }
    const size_t n = args.positional().size();
    if (n >= count.min && n <= count.max) return args;
    if (count.min == count.max) {
        const std::string number = count.min == 1 ? "one" : count.min == 2 ? "two" : std::to_string(count.min);
        throw UsageError(command + " needs exactly " + number + " " + what);
    }
    if (n < count.min) throw UsageError(command + " needs at least " + (count.min == 1 ? std::string("one") : std::to_string(count.min)) + " " + what);
    throw UsageError(command + " takes at most " + (count.max == 1 ? std::string("one") : std::to_string(count.max)) + " " + what);
}

}  // namespace foldvr::cli
