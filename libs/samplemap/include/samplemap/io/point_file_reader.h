// Reading the points of a map made by another tool (Open3D, PCL, CloudCompare, a script), so
// that any map can be evaluated against the data (Ch. 2).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace samplemap {

/// True when `path` names a format read_point_file() reads, by its extension
/// (.ply, .pcd, .txt, any case).
bool is_point_file(const std::string& path);

/// The x, y of every point of `path` (z and other properties are ignored):
///   .ply  ASCII or binary_little_endian; a `vertex` element with float or double x and y
///         and any other fixed-size properties; other elements may follow it (elements
///         before it must have no list properties)
///   .pcd  PCL's ASCII or binary DATA; FIELDS with x and y of SIZE 4 or 8 and TYPE F, any
///         other fields (and COUNTs) beside them
///   .txt  "x y" (or "x y z") per line, separated by blanks or by commas; '#' starts a
///         comment; blank lines are skipped
/// gzipped files are read too. Strict: anything else, a count the data does not match,
/// a value that is not a finite number, trailing data and a file without points throw
/// InputError, one line naming the file and the line (the byte offset in binary data).
/// Memory grows with the points read, never with a count a header claims.
std::vector<Eigen::Vector2d> read_point_file(const std::string& path);

/// read_point_file() of a file's bytes (gunzipped), read by the caller; `path` gives the
/// format by its extension and names the file in errors.
std::vector<Eigen::Vector2d> parse_point_file(const std::string& bytes, const std::string& path);

}  // namespace samplemap
