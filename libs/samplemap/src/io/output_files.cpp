#include "samplemap/io/output_files.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace samplemap {
namespace {

// A unique temporary name in the destination's folder, so that the final rename stays on one
// file system and is atomic.
std::string temporary_for(const std::string& path) {
    static unsigned counter = 0;
    return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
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
    std::vector<std::string> temporaries;
    try {
        for (const auto& [path, bytes] : files) {
            if (std::filesystem::is_directory(path)) throw OutputError(path + ": is a directory");
            temporaries.push_back(temporary_for(path));
            write_whole(temporaries.back(), bytes);
        }
    } catch (...) {
        for (const std::string& t : temporaries)
            std::remove(t.c_str());
        throw;
    }
    for (std::size_t i = 0; i < files.size(); ++i)
        if (std::rename(temporaries[i].c_str(), files[i].first.c_str()) != 0) {
            const std::string reason = std::strerror(errno);
            for (std::size_t j = i; j < files.size(); ++j)
                std::remove(temporaries[j].c_str());
            throw OutputError(files[i].first + ": cannot move into place: " + reason);
        }
}

}  // namespace samplemap
