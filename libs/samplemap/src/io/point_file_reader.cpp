#include "samplemap/io/point_file_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string_view>

#include "io/number_text.h"
#include "io/scan_checks.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/input_error.h"

namespace samplemap {
namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

/// Quoted for an error message, cut short: a garbage line may be megabytes long.
std::vector<std::string_view> split_blanks(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
            ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t')
            ++i;
        if (i > start) words.push_back(line.substr(start, i - start));
    }
    return words;
}

/// The lines of a text one by one, numbered from 1, each without its '\n' or "\r\n".
class Lines {
  public:
    Lines(std::string_view bytes, const std::string& path) : bytes_(bytes), path_(path) {}

    bool next(std::string_view& line) {
        if (offset_ >= bytes_.size()) return false;
        std::size_t end = bytes_.find('\n', offset_);
        if (end == std::string_view::npos) end = bytes_.size();
        line = bytes_.substr(offset_, end - offset_);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        offset_ = std::min(end + 1, bytes_.size());
        ++number_;
        return true;
    }
    /// The next line; InputError when the text ends, saying what was expected.
    std::string_view expect(const std::string& what) {
        std::string_view line;
        if (!next(line)) throw InputError::at(path_, number_ + 1, "file ends; expected " + what);
        return line;
    }
    InputError error(const std::string& what) const { return error_at(number_, what); }
    InputError error_at(std::size_t line, const std::string& what) const {
        return InputError::at(path_, line, what);
    }
    std::size_t number() const { return number_; }
    std::size_t offset() const { return offset_; }

  private:
    std::string_view bytes_;
    const std::string& path_;
    std::size_t offset_ = 0, number_ = 0;
};

/// A scalar property (PLY) or field (PCD): 'F' float, 'I' signed, 'U' unsigned integer.
struct Field {
    std::string name;
    int size = 0;
    char type = 'F';
    std::uint64_t count = 1;
    std::size_t line = 0;  ///< of the header that declares it, for errors
};

/// The fields of a point record, and where x and y are in it.
struct Record {
    std::vector<Field> fields;
    std::size_t values = 0;  ///< numbers per point (counts summed)
    std::size_t bytes = 0;   ///< bytes per point in binary data
    std::size_t x_value = 0, y_value = 0, x_byte = 0, y_byte = 0;
    int x_size = 0, y_size = 0;

    /// Locates x and y; they must be single float or double values.
    void locate(const Lines& lines) {
        bool x = false, y = false;
        for (const Field& f : fields) {
            if (f.name == "x" || f.name == "y") {
                if (f.type != 'F' || (f.size != 4 && f.size != 8) || f.count != 1)
                    throw lines.error_at(f.line, f.name + " must be one float or double value");
                (f.name == "x" ? x_value : y_value) = values;
                (f.name == "x" ? x_byte : y_byte) = bytes;
                (f.name == "x" ? x_size : y_size) = f.size;
                (f.name == "x" ? x : y) = true;
            }
            values += f.count;
            bytes += static_cast<std::size_t>(f.size) * f.count;
        }
        if (!x || !y) throw lines.error("the points have no x and y");
    }
};

/// A little-endian float or double at p.
double read_real(const char* p, int size) {
    if (size == 4) {
        std::uint32_t bits = 0;
        for (int b = 3; b >= 0; --b)
            bits = (bits << 8) | static_cast<unsigned char>(p[b]);
        float value;
        std::memcpy(&value, &bits, sizeof value);
        return value;
    }
    std::uint64_t bits = 0;
    for (int b = 7; b >= 0; --b)
        bits = (bits << 8) | static_cast<unsigned char>(p[b]);
    double value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

void read_ascii_points(Lines& lines, const Record& record, std::uint64_t count,
                       std::vector<Eigen::Vector2d>& points) {
    for (std::uint64_t i = 0; i < count; ++i) {
        const std::string_view line = lines.expect("point " + std::to_string(i + 1) + " of the " +
                                                   std::to_string(count) + " declared");
        const std::vector<std::string_view> words = split_blanks(line);
        if (words.size() != record.values)
            throw lines.error("expected " + std::to_string(record.values) + " numbers, found " +
                              std::to_string(words.size()));
        for (const std::string_view w : words)
            if (!parse_number(w)) throw lines.error("not a number: " + quoted_excerpt(w));
        const double x = *parse_number(words[record.x_value]);
        const double y = *parse_number(words[record.y_value]);
        if (const std::string problem = point_problem(x, y); !problem.empty())
            throw lines.error("the point " + problem);
        points.emplace_back(x, y);
    }
}

/// Reads `count` binary records from `offset`; returns the offset after them.
std::size_t read_binary_points(std::string_view bytes, std::size_t offset, const Record& record,
                               std::uint64_t count, const std::string& path,
                               std::vector<Eigen::Vector2d>& points) {
    const std::uint64_t present = (bytes.size() - offset) / record.bytes;
    if (present < count)
        throw InputError::at(path, "binary data ends after " + std::to_string(present) +
                                       " of the " + std::to_string(count) +
                                       " points declared (truncated)");
    for (std::uint64_t i = 0; i < count; ++i, offset += record.bytes) {
        const double x = read_real(bytes.data() + offset + record.x_byte, record.x_size);
        const double y = read_real(bytes.data() + offset + record.y_byte, record.y_size);
        if (const std::string problem = point_problem(x, y); !problem.empty())
            throw InputError::at(path, "point " + std::to_string(i + 1) + " (byte " +
                                           std::to_string(offset) + ") " + problem);
        points.emplace_back(x, y);
    }
    return offset;
}

void expect_no_more_lines(Lines& lines) {
    std::string_view line;
    while (lines.next(line))
        if (!split_blanks(line).empty())
            throw lines.error("data after the points declared: " + quoted_excerpt(line));
}

std::optional<Field> ply_scalar(std::string_view type, std::string_view name) {
    struct Type {
        const char* names[2];
        int size;
        char kind;
    };
    static const Type types[] = {{{"char", "int8"}, 1, 'I'},     {{"uchar", "uint8"}, 1, 'U'},
                                 {{"short", "int16"}, 2, 'I'},   {{"ushort", "uint16"}, 2, 'U'},
                                 {{"int", "int32"}, 4, 'I'},     {{"uint", "uint32"}, 4, 'U'},
                                 {{"float", "float32"}, 4, 'F'}, {{"double", "float64"}, 8, 'F'}};
    for (const Type& t : types)
        if (type == t.names[0] || type == t.names[1])
            return Field{std::string(name), t.size, t.kind, 1, 0};
    return std::nullopt;
}

/// A little-endian unsigned or signed integer of `size` bytes at p, as PLY's list counts are;
/// nullopt for a negative one.
std::optional<std::uint64_t> read_count(const char* p, const Field& type) {
    std::uint64_t bits = 0;
    for (int b = type.size - 1; b >= 0; --b)
        bits = (bits << 8) | static_cast<unsigned char>(p[b]);
    if (type.type == 'I' && (bits >> (8 * type.size - 1)) != 0) return std::nullopt;
    return bits;
}

/// A PLY element: its scalar properties as a record, and its list properties, which make its
/// records' sizes vary.
struct PlyElement {
    std::string name;
    std::uint64_t count = 0;
    std::size_t line = 0;
    Record record;
    struct List {
        Field count, item;
    };
    std::vector<List> lists;
    /// Properties in declaration order: index into record.fields (>= 0) or ~index into lists.
    std::vector<long> order;
};

/// Skips `element`'s binary records from `offset`, each by the sizes its header declares
/// (list counts read as they come); returns the offset after them. Every count is bounded by
/// the bytes left, so a lying header ends in "truncated", never in a long loop.
std::size_t skip_binary_element(std::string_view bytes, std::size_t offset,
                                const PlyElement& element, const std::string& path) {
    const auto ends_inside = [&] {
        return InputError::at(path, "binary data ends inside element '" +
                                        printable_excerpt(element.name) + "' (truncated)");
    };
    std::size_t fixed = 0;
    for (const Field& f : element.record.fields)
        fixed += static_cast<std::size_t>(f.size);
    if (element.lists.empty()) {
        if (fixed > 0 && element.count > (bytes.size() - offset) / fixed) throw ends_inside();
        return offset + static_cast<std::size_t>(element.count) * fixed;
    }
    for (std::uint64_t i = 0; i < element.count; ++i) {
        for (const long index : element.order) {
            if (index >= 0) {
                const std::size_t size =
                    static_cast<std::size_t>(element.record.fields[index].size);
                if (size > bytes.size() - offset) throw ends_inside();
                offset += size;
                continue;
            }
            const PlyElement::List& list = element.lists[static_cast<std::size_t>(~index)];
            const std::size_t count_size = static_cast<std::size_t>(list.count.size);
            if (count_size > bytes.size() - offset) throw ends_inside();
            const auto n = read_count(bytes.data() + offset, list.count);
            if (!n)
                throw InputError::at(path, "negative list length in element '" +
                                               printable_excerpt(element.name) + "' at byte " +
                                               std::to_string(offset));
            offset += count_size;
            if (*n > (bytes.size() - offset) / static_cast<std::size_t>(list.item.size))
                throw ends_inside();
            offset += static_cast<std::size_t>(*n) * static_cast<std::size_t>(list.item.size);
        }
    }
    return offset;
}

std::vector<Eigen::Vector2d> read_ply(std::string_view bytes, const std::string& path) {
    Lines lines(bytes, path);
    if (lines.expect("'ply'") != "ply") throw lines.error("not a PLY file (no 'ply' line)");
    std::vector<PlyElement> elements;
    std::string format;
    for (;;) {
        const std::string_view line = lines.expect("'end_header'");
        const std::vector<std::string_view> w = split_blanks(line);
        if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
        if (w[0] == "end_header" && w.size() == 1) break;
        if (w[0] == "format" && w.size() == 3) {
            format = std::string(w[1]);
            if (format != "ascii" && format != "binary_little_endian")
                throw lines.error("PLY format " + quoted_excerpt(w[1]) +
                                  " is not supported (ascii or binary_little_endian)");
        } else if (w[0] == "element" && w.size() == 3) {
            const auto count = parse_whole(w[2]);
            if (!count) throw lines.error("bad element count " + quoted_excerpt(w[2]));
            PlyElement element;
            element.name = std::string(w[1]);
            element.count = *count;
            element.line = lines.number();
            elements.push_back(std::move(element));
        } else if (w[0] == "property" && !elements.empty() && w.size() == 5 && w[1] == "list") {
            const auto count = ply_scalar(w[2], w[4]), item = ply_scalar(w[3], w[4]);
            if (!count || count->type == 'F')
                throw lines.error("bad list length type " + quoted_excerpt(w[2]));
            if (!item) throw lines.error("unknown property type " + quoted_excerpt(w[3]));
            PlyElement& e = elements.back();
            e.order.push_back(~static_cast<long>(e.lists.size()));
            e.lists.push_back({*count, *item});
        } else if (w[0] == "property" && !elements.empty() && w.size() == 3) {
            const auto field = ply_scalar(w[1], w[2]);
            if (!field) throw lines.error("unknown property type " + quoted_excerpt(w[1]));
            PlyElement& e = elements.back();
            e.order.push_back(static_cast<long>(e.record.fields.size()));
            e.record.fields.push_back(*field);
            e.record.fields.back().line = lines.number();
        } else {
            throw lines.error("not a PLY header line: " + quoted_excerpt(line));
        }
    }
    if (format.empty()) throw lines.error("the PLY header has no format line");
    const auto vertex = std::find_if(elements.begin(), elements.end(),
                                     [](const PlyElement& e) { return e.name == "vertex"; });
    if (vertex == elements.end()) throw lines.error("the PLY header has no vertex element");
    if (!vertex->lists.empty())
        throw lines.error_at(vertex->line, "list properties in vertices are not supported");
    vertex->record.locate(lines);

    // Elements come in the header's order; those other than the vertices are skipped.
    std::vector<Eigen::Vector2d> points;
    if (format == "ascii") {
        std::string_view skipped;
        for (auto e = elements.begin(); e != elements.end(); ++e) {
            if (e == vertex) {
                read_ascii_points(lines, vertex->record, vertex->count, points);
                continue;
            }
            for (std::uint64_t i = 0; i < e->count; ++i)
                if (!lines.next(skipped))
                    throw lines.error("file ends inside element '" + printable_excerpt(e->name) +
                                      "'");
        }
        expect_no_more_lines(lines);
    } else {
        std::size_t offset = lines.offset();
        for (auto e = elements.begin(); e != elements.end(); ++e)
            offset = e == vertex ? read_binary_points(bytes, offset, vertex->record, vertex->count,
                                                      path, points)
                                 : skip_binary_element(bytes, offset, *e, path);
        if (offset != bytes.size())
            throw InputError::at(path, std::to_string(bytes.size() - offset) +
                                           " bytes of data after the elements declared");
    }
    return points;
}

std::vector<Eigen::Vector2d> read_pcd(std::string_view bytes, const std::string& path) {
    Lines lines(bytes, path);
    Record record;
    std::vector<std::string_view> sizes, types, counts;
    std::optional<std::uint64_t> width, height, points_declared;
    std::string data;
    while (data.empty()) {
        const std::string_view line = lines.expect("'DATA'");
        const std::vector<std::string_view> w = split_blanks(line);
        if (w.empty() || w[0].front() == '#') continue;
        const std::vector<std::string_view> values(w.begin() + 1, w.end());
        const auto whole = [&]() {
            const auto v = values.size() == 1 ? parse_whole(values[0]) : std::nullopt;
            if (!v) throw lines.error("expected one whole number: " + quoted_excerpt(line));
            return *v;
        };
        if (w[0] == "VERSION" || w[0] == "VIEWPOINT") {
        } else if (w[0] == "FIELDS") {
            for (const std::string_view name : values)
                record.fields.push_back({std::string(name), 0, 'F', 1, lines.number()});
        } else if (w[0] == "SIZE") {
            sizes = values;
        } else if (w[0] == "TYPE") {
            types = values;
        } else if (w[0] == "COUNT") {
            counts = values;
        } else if (w[0] == "WIDTH") {
            width = whole();
        } else if (w[0] == "HEIGHT") {
            height = whole();
        } else if (w[0] == "POINTS") {
            points_declared = whole();
        } else if (w[0] == "DATA" && values.size() == 1) {
            data = std::string(values[0]);
            if (data != "ascii" && data != "binary")
                throw lines.error("PCD DATA " + quoted_excerpt(values[0]) +
                                  " is not supported (ascii or binary)");
        } else {
            throw lines.error("not a PCD header line: " + quoted_excerpt(line));
        }
    }
    const std::size_t n = record.fields.size();
    if (n == 0 || sizes.size() != n || types.size() != n || (!counts.empty() && counts.size() != n))
        throw lines.error("FIELDS, SIZE, TYPE (and COUNT) must list the same number of fields");
    for (std::size_t f = 0; f < n; ++f) {
        Field& field = record.fields[f];
        const auto size = parse_whole(sizes[f]);
        if (!size || (*size != 1 && *size != 2 && *size != 4 && *size != 8))
            throw lines.error("bad SIZE " + quoted_excerpt(sizes[f]));
        field.size = static_cast<int>(*size);
        if (types[f] != "F" && types[f] != "I" && types[f] != "U")
            throw lines.error("bad TYPE " + quoted_excerpt(types[f]));
        field.type = types[f].front();
        if (!counts.empty()) {
            const auto count = parse_whole(counts[f]);
            if (!count || *count == 0 || *count > 1u << 20)
                throw lines.error("bad COUNT " + quoted_excerpt(counts[f]));
            field.count = *count;
        }
    }
    record.locate(lines);
    if (!points_declared && !(width && height)) throw lines.error("no POINTS in the header");
    if (width && height && *height != 0 && *width > UINT64_MAX / *height)
        throw lines.error("WIDTH x HEIGHT is too large");
    const std::uint64_t count = points_declared ? *points_declared : *width * *height;
    if (width && height && *width * *height != count)
        throw lines.error("POINTS is not WIDTH x HEIGHT");

    std::vector<Eigen::Vector2d> points;
    if (data == "ascii") {
        read_ascii_points(lines, record, count, points);
        expect_no_more_lines(lines);
    } else {
        const std::size_t end =
            read_binary_points(bytes, lines.offset(), record, count, path, points);
        if (end != bytes.size())
            throw InputError::at(path, std::to_string(bytes.size() - end) +
                                           " bytes of data after the points declared");
    }
    return points;
}

std::vector<Eigen::Vector2d> read_text_points(std::string_view bytes, const std::string& path) {
    Lines lines(bytes, path);
    std::vector<Eigen::Vector2d> points;
    std::string_view line;
    while (lines.next(line)) {
        line = line.substr(0, line.find('#'));
        std::vector<std::string_view> words;
        if (line.find(',') == std::string_view::npos) {
            words = split_blanks(line);
        } else {
            for (std::size_t start = 0;;) {
                const std::size_t comma = line.find(',', start);
                const std::vector<std::string_view> w =
                    split_blanks(line.substr(start, comma - start));
                if (w.size() != 1) throw lines.error("expected one number between commas");
                words.push_back(w[0]);
                if (comma == std::string_view::npos) break;
                start = comma + 1;
            }
        }
        if (words.empty()) continue;
        if (words.size() != 2 && words.size() != 3)
            throw lines.error("expected x y (or x y z), found " + std::to_string(words.size()) +
                              " fields");
        for (const std::string_view w : words)
            if (!parse_real(w)) throw lines.error("not a finite number: " + quoted_excerpt(w));
        const double x = *parse_real(words[0]), y = *parse_real(words[1]);
        if (const std::string problem = point_problem(x, y); !problem.empty())
            throw lines.error("the point " + problem);
        points.emplace_back(x, y);
    }
    return points;
}

}  // namespace

bool is_point_file(const std::string& path) {
    const std::string ext = lower_extension(path);
    return ext == ".ply" || ext == ".pcd" || ext == ".txt";
}

std::vector<Eigen::Vector2d> read_point_file(const std::string& path) {
    return parse_point_file(read_input_file(path), path);
}

std::vector<Eigen::Vector2d> parse_point_file(const std::string& bytes, const std::string& path) {
    const std::string ext = lower_extension(path);
    if (!is_point_file(path))
        throw InputError::at(path, "unknown map format " + quoted_excerpt(ext) +
                                       " (expected .samplemap, .ply, .pcd or .txt)");
    std::vector<Eigen::Vector2d> points = ext == ".ply"   ? read_ply(bytes, path)
                                          : ext == ".pcd" ? read_pcd(bytes, path)
                                                          : read_text_points(bytes, path);
    if (points.empty()) throw InputError::at(path, "the map has no points");
    return points;
}

}  // namespace samplemap
