// A small parser for "sub-command [options] positional…" command lines.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace rawlog_reducer {

/// A mistake in how the program was called; main prints it with a hint to --help.
class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct OptionSpec {
    std::set<std::string> flags;   ///< options without a value, e.g. "--json"
    std::set<std::string> values;  ///< options taking a value, "--max-range 8" or "--max-range=8"
};

class CommandLine {
  public:
    /// Throws UsageError for an unknown option or a missing value.
    CommandLine(const std::vector<std::string>& args, const OptionSpec& spec);

    bool flag(const std::string& name) const { return flags_.count(name) > 0; }
    std::optional<std::string> value(const std::string& name) const;
    /// The option as a number, `fallback` when absent; UsageError when it is not a number.
    double number(const std::string& name, double fallback) const;
    const std::vector<std::string>& positional() const { return positional_; }

  private:
    std::set<std::string> flags_;
    std::map<std::string, std::string> values_;
    std::vector<std::string> positional_;
};

}  // namespace rawlog_reducer
