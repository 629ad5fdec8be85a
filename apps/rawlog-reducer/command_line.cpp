#include "command_line.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "samplemap/reducers/size_targeting.h"

namespace rawlog_reducer {

CommandLine::CommandLine(const std::vector<std::string>& args, const OptionSpec& spec) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        const std::size_t equals = arg.find('=');
        const std::string name = arg.substr(0, equals);
        const bool long_option = arg.size() > 2 && arg.compare(0, 2, "--") == 0;
        const bool known = spec.flags.count(name) || spec.values.count(name);
        if (!long_option && !known) {  // short options exist only where the spec lists them
            positional_.push_back(arg);
            continue;
        }
        if (spec.flags.count(name)) {
            if (equals != std::string::npos) throw UsageError(name + " takes no value");
            flags_.insert(name);
        } else if (spec.values.count(name)) {
            if (equals != std::string::npos) {
                values_[name] = arg.substr(equals + 1);
            } else {
                if (i + 1 >= args.size()) throw UsageError(name + " needs a value");
                values_[name] = args[++i];
            }
        } else {
            throw UsageError("unknown option " + name);
        }
    }
}

std::optional<std::string> CommandLine::value(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

double CommandLine::number(const std::string& name, double fallback) const {
    const auto text = value(name);
    return text ? parse_number(*text, name) : fallback;
}

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::stringstream stream(text);
    for (std::string part; std::getline(stream, part, separator);)
        parts.push_back(part);
    return parts;
}

double parse_number(const std::string& text, const std::string& option) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v))
        throw UsageError(option + " expects a number, got '" + text + "'");
    return v;
}

std::size_t parse_size(const std::string& text, std::size_t n, const std::string& option) {
    const std::optional<std::size_t> size = samplemap::parse_map_size(text, n);
    if (!size) throw UsageError(option + " must be a positive count or a percentage in (0, 100]");
    return *size;
}

}  // namespace rawlog_reducer
