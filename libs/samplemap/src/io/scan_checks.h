// What a reader accepts as a scan or a map point: finite poses and bearings of sane magnitude,
// ranges that are non-negative or "no return". Every reader checks its scans here, so no NaN or
// absurd coordinate reaches the reducers' grids (a pose at 1e9 m would make a grid of 10^20 cells).
#pragma once

#include <string>

#include "samplemap/types.h"

namespace samplemap {

/// Poses, and the points of every map read, lie within this distance of the origin along each
/// axis, metres (a building, a campus, a city): within it every grid, index and picture the
/// library makes of them has a finite, representable extent.
constexpr double kMaxCoordinate = 1e6;
/// Headings and bearings lie within ± this, radians (unwrapped headings grow slowly).
constexpr double kMaxAngle = 1e4;

/// Empty when a map point (x, y) can be used, else what is wrong with it: "is not finite" or
/// "lies more than 1e6 m from the origin". Every map reader checks its points here.
std::string point_problem(double x, double y);

/// Empty when `scan` can be used, else what is wrong with it, e.g. "robot pose is not finite".
std::string scan_problem(const Scan& scan);

/// Throws InputError naming log.source and the scan (1-based, in log order) for the first scan
/// with a problem.
void check_scans(const ScanLog& log);

/// Throws InputError naming log.source when its poses are odometry (ScanLog::
/// poses_are_odometry) and odometry is not accepted: the one refusal of unaligned logs, with
/// the remedies, for every format.
void require_aligned(const ScanLog& log, bool accept_odometry);

}  // namespace samplemap
