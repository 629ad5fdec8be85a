// What every fuzz target shares: the input as bytes, and the one outcome a reader may have
// besides success, a samplemap::InputError (anything else escaping is a finding).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace samplemap::fuzz {

inline std::string bytes_of(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace samplemap::fuzz
