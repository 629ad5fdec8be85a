// Numbers as text: the one place where text from outside (flags, .ini values, file headers)
// becomes a number, and where numbers become text that reads back to the same value.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace samplemap {

/// The shorter of %.15g and %.17g that parses back to exactly `value` (0.1 stays "0.1").
std::string round_trip_decimal(double value);

/// A decimal number, the whole text and nothing else (no blanks, hexadecimal or "0.o5"); "inf"
/// and "nan" parse, so a reader can name them. nullopt otherwise.
std::optional<double> parse_number(std::string_view text);

/// parse_number, finite values only ("1e999" and "nan" are not).
std::optional<double> parse_real(std::string_view text);

/// A whole number from 0 to 2^64 − 1 written in decimal digits only (no sign, point or
/// exponent), parsed as an integer so that every value is exact; nullopt otherwise.
std::optional<std::uint64_t> parse_whole(std::string_view text);

}  // namespace samplemap
