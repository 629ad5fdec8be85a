// Decoding an MRPT archive in a child process. MRPT 2.5's deserialisers trust the sizes they
// read (a byte-flipped scan or matrix can ask for gigabytes) and some dereference what a corrupt
// file leaves null; we cannot change MRPT, so its code runs where a crash, an allocation beyond
// the memory budget or a hang ends a child, and the caller gets one line saying which.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "samplemap/types.h"

namespace samplemap::mrpt_adapter {

/// Where the decoding has got to, in memory shared with the parent, so that a child that dies
/// still tells which object killed it.
struct DecodeProgress {
    std::uint64_t object = 0;     ///< the top-level object being read, from 1; 0 before the first
    std::uint64_t from_byte = 0;  ///< where it starts in the file
    char class_name[96] = {};     ///< its class as stored, made printable; may be cut short
    /// errno when a crash signal arrived: ENOMEM means an allocation had been refused, and
    /// MRPT's aligned allocator returns null then rather than throw, so the crash is its use.
    int errno_at_crash = 0;
};

/// "in object N (class C, from byte B)", or "before its first object".
std::string decoding_position(const DecodeProgress& progress);

struct DecodeLimits {
    /// The memory budget: address space the child may add, beyond `content_bytes`, to what
    /// the parent already holds (RLIMIT_AS, set relative to the parent's, so that a
    /// sanitizer's reserved shadow does not count).
    std::uint64_t budget_bytes = 0;
    /// What decoding the file itself needs, which the budget does not count (as it counts
    /// no log: the input limit bounds that).
    std::uint64_t content_bytes = 0;
    double seconds = 0;  ///< wall-clock time, after which the child is killed
};

/// Runs decode() in a forked child within `limits`, its standard output and error captured
/// (MRPT prints exception dumps there; none reaches the user), and returns the ScanLog it
/// made. An InputError the child throws is rethrown here; a child killed by a signal, refused
/// memory, or out of time becomes an InputError naming `path` and the object it was reading.
ScanLog decode_in_child(const std::function<ScanLog(DecodeProgress&)>& decode,
                        const DecodeLimits& limits, const std::string& path);

}  // namespace samplemap::mrpt_adapter
