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

/// The pieces of "a,b,c".
std::vector<std::string> split(const std::string& text, char separator);

/// A finite number, or UsageError naming `option`.
double parse_number(const std::string& text, const std::string& option);

/// "K" (a count) or "P%" (a percentage of n, at least 1), or UsageError naming `option`.
std::size_t parse_size(const std::string& text, std::size_t n, const std::string& option);

}  // namespace rawlog_reducer
