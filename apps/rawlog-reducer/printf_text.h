// printf-style formatting into a std::string, for the app's reports and export files.
#pragma once

#include <string>

namespace rawlog_reducer {

/// `pattern` filled in as printf does, however long the result.
std::string format(const char* pattern, ...) __attribute__((format(printf, 1, 2)));

}  // namespace rawlog_reducer
