// Names of enumerators for text (command line, .ini, files): one table per enum, looked up
// both ways.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace samplemap::detail {

template <class Enum>
struct EnumName {
    Enum value;
    const char* name;
};

template <class Enum, std::size_t N>
std::optional<Enum> enum_from_name(const EnumName<Enum> (&table)[N], const std::string& name) {
    for (const EnumName<Enum>& entry : table)
        if (name == entry.name) return entry.value;
    return std::nullopt;
}

template <class Enum, std::size_t N>
const char* name_of(const EnumName<Enum> (&table)[N], Enum value) {
    for (const EnumName<Enum>& entry : table)
        if (value == entry.value) return entry.name;
    return "?";
}

}  // namespace samplemap::detail
