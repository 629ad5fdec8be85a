#include "io/output_files.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace samplemap {
namespace {

namespace fs = std::filesystem;

// A unique temporary name in the destination's folder, so that the final rename stays on one
// file system and is atomic; hidden, and short enough for NAME_MAX whatever the name's length.
std::string temporary_for(const fs::path& path) {
    static unsigned counter = 0;
    const std::string name = path.filename().string().substr(0, 200);
    return (path.parent_path() /
            ("." + name + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++)))
        .string();
}

// Where the bytes for `path` go: a symbolic link is written through (its target is replaced
// and the link kept); a directory, device, pipe or socket is refused.
fs::path destination_of(const std::string& path) {
    std::error_code ec;
    fs::path target = path;
    if (fs::is_symlink(fs::symlink_status(path, ec))) {
        target = fs::weakly_canonical(path, ec);
        if (ec) throw OutputError(path + ": cannot follow the link: " + ec.message());
    }
    const fs::file_status status = fs::status(target, ec);
    if (fs::is_directory(status)) throw OutputError(path + ": is a directory");
    if (fs::exists(status) && !fs::is_regular_file(status))
        throw OutputError(path + ": is not a regular file (a device, pipe or socket)");
    return target;
}

void write_whole(const std::string& path, const std::string& bytes) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw OutputError(path + ": cannot create: " + std::strerror(errno));
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    const int saved = errno;
    if (std::fclose(f) != 0 || !written)
        throw OutputError(path + ": write failed: " + std::strerror(written ? errno : saved));
}

}  // namespace

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
    std::vector<fs::path> destinations;
    for (const auto& [path, bytes] : files) {
        destinations.push_back(destination_of(path));
        for (std::size_t i = 0; i + 1 < destinations.size(); ++i)
            if (fs::weakly_canonical(destinations[i]) == fs::weakly_canonical(destinations.back()))
                throw OutputError(path + ": written twice (also as " + files[i].first + ")");
    }
    std::vector<std::string> temporaries;
    try {
        for (std::size_t i = 0; i < files.size(); ++i) {
            temporaries.push_back(temporary_for(destinations[i]));
            write_whole(temporaries.back(), files[i].second);
        }
    } catch (...) {
        for (const std::string& t : temporaries)
            std::remove(t.c_str());
        throw;
    }
    for (std::size_t i = 0; i < files.size(); ++i)
        if (std::rename(temporaries[i].c_str(), destinations[i].c_str()) != 0) {
            const std::string reason = std::strerror(errno);
            for (std::size_t j = i; j < files.size(); ++j)
                std::remove(temporaries[j].c_str());
            throw OutputError(files[i].first + ": cannot move into place: " + reason);
        }
}

}  // namespace samplemap
