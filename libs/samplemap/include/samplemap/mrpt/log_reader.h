// Reading any supported log into aligned scans: MRPT's files here, CARMEN text logs by the
// core's reader (samplemap/io/log_reader.h).
#pragma once

#include <optional>
#include <string>

#include "samplemap/geometry/memory_budget.h"
#include "samplemap/io/log_reader.h"
#include "samplemap/types.h"

namespace samplemap::mrpt_adapter {

/// The core's options (CARMEN's, the input budget, whether odometry is accepted: MRPT
/// rawlogs only carry odometry) and MRPT's.
struct ReadOptions : LogReadOptions {
    /// MRPT scans only: the aperture (radians) their beams spread over, replacing the one each
    /// CObservation2DRangeScan stores, for files written with a wrong one. The beams are laid
    /// out as CARMEN lays out this field of view (carmen_laser_angles: 1° steps from −90° for
    /// 180 beams over 180°), since such files come from CARMEN logs; so a carmen2simplemap file
    /// read with π gives the CARMEN log's samples. CARMEN logs state their own field of view
    /// and ignore it.
    std::optional<double> aperture;
    /// MRPT files only. MRPT 2.5's deserialisers trust the sizes a file states (a flipped byte
    /// can ask for gigabytes) and some crash on a corrupt file, so they run in a child process
    /// (fork) that may add at most `memory` to the address space beyond what the file's own
    /// content needs (64 MiB and 16 bytes per byte) and take a minute plus a second per MiB; a
    /// crash, refused memory or timeout there is an InputError naming the object being read, and
    /// MRPT's exception dumps are discarded. The child uses malloc (which glibc keeps usable after
    /// fork) and MRPT's class registry: a program whose other threads may be inside MRPT's registry
    /// (registering or deserialising classes) while it reads should read before starting them, or
    /// set this to false and accept MRPT's behaviour in-process.
    bool isolate_mrpt_decoding = true;
    /// The budget of MRPT's decoding (the one memory budget, LearningOptions::memory_budget_mb).
    MemoryBudget memory;
};

/// Reads a CARMEN log (.log/.clf), an MRPT rawlog (any of its three layouts) or an MRPT
/// simplemap (.simplemap, .simplemap.gz); gzip and the format are recognised from the content.
/// Throws InputError with one line naming the file for anything it cannot use.
///
/// MRPT's carmen2simplemap (2.5) spreads a FLASER scan's n beams over n·0.5°, so intel's
/// 180-beam 180° scans become 90° scans and a map of them is folded. An MRPT file with 2-D
/// scans of 180 beams over 90° gets, unless ReadOptions::aperture is set, a warning in
/// ScanLog::warnings that names this cause and the remedies.
ScanLog read_log(const std::string& path, const ReadOptions& options = {});

/// read_log() of a file's bytes (gunzipped), read by the caller; `path` names it in errors.
ScanLog parse_log(const std::string& bytes, const std::string& path,
                  const ReadOptions& options = {});

}  // namespace samplemap::mrpt_adapter
