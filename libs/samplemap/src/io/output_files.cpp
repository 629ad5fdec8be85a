#include "io/output_files.h"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>

namespace samplemap {
namespace {

namespace fs = std::filesystem;

// ---- Temporaries removed on SIGINT, SIGTERM and SIGHUP --------------------------------------
//
// A signal handler may only make async-signal-safe calls (unlink, sigaction, raise) on data it
// can read whatever the interrupted thread was doing: fixed slots, each published by an atomic
// flag after its path is written, so a half-written path is never read.

constexpr std::size_t kSlots = 64;
constexpr int kCaughtSignals[] = {SIGINT, SIGTERM, SIGHUP};

struct TemporarySlot {
    std::atomic<bool> used{false};
    char path[PATH_MAX] = {};
};
std::array<TemporarySlot, kSlots> g_slots;
// While the renames run, a signal is held until they are done (or undone), so that it cannot
// stop a command between two renames.
std::atomic<int> g_committing{0};
std::atomic<int> g_held_signal{0};
struct sigaction g_previous[std::size(kCaughtSignals)];

void remove_temporaries_and_reraise(int signal_number) {
    if (g_committing.load() > 0) {
        g_held_signal.store(signal_number);
        return;
    }
    for (TemporarySlot& slot : g_slots)
        if (slot.used.load()) ::unlink(slot.path);
    for (std::size_t i = 0; i < std::size(kCaughtSignals); ++i)
        if (kCaughtSignals[i] == signal_number) ::sigaction(signal_number, &g_previous[i], nullptr);
    ::raise(signal_number);
}

void install_handlers_once() {
    static std::once_flag once;
    std::call_once(once, [] {
        for (std::size_t i = 0; i < std::size(kCaughtSignals); ++i) {
            struct sigaction action = {};
            action.sa_handler = remove_temporaries_and_reraise;
            sigemptyset(&action.sa_mask);
            ::sigaction(kCaughtSignals[i], nullptr, &g_previous[i]);
            // A signal the program ignores stays ignored; one it handles itself keeps its handler.
            if (g_previous[i].sa_handler == SIG_DFL)
                ::sigaction(kCaughtSignals[i], &action, nullptr);
        }
    });
}

/// A file this process creates and must not leave behind: registered for the signal handler
/// while it exists under its temporary name, unlinked on destruction unless kept.
class Temporary {
  public:
    explicit Temporary(std::string path) : path_(std::move(path)) {
        install_handlers_once();
        if (path_.size() >= PATH_MAX) return;  // creating it will fail and say so
        static std::mutex slots;
        const std::lock_guard<std::mutex> lock(slots);
        for (TemporarySlot& s : g_slots)
            if (!s.used.load()) {
                std::memcpy(s.path, path_.c_str(), path_.size() + 1);
                s.used.store(true);
                slot_ = &s;
                break;
            }
    }
    Temporary(const Temporary&) = delete;
    Temporary& operator=(const Temporary&) = delete;
    ~Temporary() {
        if (!kept_) ::unlink(path_.c_str());
        if (slot_) slot_->used.store(false);
    }
    const std::string& path() const { return path_; }
    /// The file has been renamed away (or never existed): nothing to remove.
    void keep() { kept_ = true; }

  private:
    std::string path_;
    TemporarySlot* slot_ = nullptr;
    bool kept_ = false;
};

// ---- Names --------------------------------------------------------------------------------

// A unique temporary name in the destination's folder, so that the final rename stays on one
// file system and is atomic; hidden, and short enough for NAME_MAX whatever the name's length.
std::string temporary_for(const fs::path& path, const char* kind) {
    static std::atomic<unsigned> counter{0};
    const std::string name = path.filename().string().substr(0, 200);
    return (path.parent_path() / ("." + name + "." + kind + "." + std::to_string(::getpid()) + "." +
                                  std::to_string(counter++)))
        .string();
}

std::string reason(const std::error_code& ec) {
    return ec.message();
}

// Where the bytes for `path` go: a symbolic link, dangling or not, is written through (its
// final target is replaced and the link kept); a directory, device, pipe or socket is refused,
// and so is a name the file system cannot hold. Errors name `path`, as given.
fs::path destination_of(const std::string& path) {
    std::error_code ec;
    fs::path target = path;
    for (int hops = 0; fs::is_symlink(fs::symlink_status(target, ec)); ++hops) {
        if (hops == 40) throw OutputError(path + ": cannot follow the link: too many levels");
        const fs::path next = fs::read_symlink(target, ec);
        if (ec) throw OutputError(path + ": cannot follow the link: " + reason(ec));
        target = next.is_absolute() ? next : target.parent_path() / next;
    }
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const long name_max = ::pathconf(folder.c_str(), _PC_NAME_MAX);
    if (name_max > 0 && target.filename().string().size() > static_cast<std::size_t>(name_max))
        throw OutputError(path + ": the name is longer than the file system allows (" +
                          std::to_string(name_max) + " bytes)");
    if (target.string().size() >= PATH_MAX)
        throw OutputError(path + ": the path is longer than the system allows");
    const fs::file_status status = fs::status(target, ec);
    if (ec && ec != std::errc::no_such_file_or_directory)
        throw OutputError(path + ": " + reason(ec));
    if (fs::is_directory(status)) throw OutputError(path + ": is a directory");
    if (fs::exists(status) && !fs::is_regular_file(status))
        throw OutputError(path + ": is not a regular file (a device, pipe or socket)");
    return target;
}

fs::path canonical_or_same(const fs::path& path) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(path, ec);
    return ec ? path : canonical;
}

void write_whole(const std::string& temporary, const std::string& bytes, const std::string& named) {
    std::FILE* f = std::fopen(temporary.c_str(), "wbx");
    if (!f) throw OutputError(named + ": cannot create: " + std::strerror(errno));
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    const int saved = errno;
    if (std::fclose(f) != 0 || !written)
        throw OutputError(named + ": write failed: " + std::strerror(written ? errno : saved));
}

// ---- Lock ---------------------------------------------------------------------------------

/// flock on every destination folder, taken in one order so that two runs cannot deadlock:
/// two runs onto the same outputs then commit one after the other, never interleaved.
class FolderLocks {
  public:
    explicit FolderLocks(const std::vector<fs::path>& destinations) {
        std::vector<fs::path> folders;
        for (const fs::path& d : destinations)
            folders.push_back(canonical_or_same(d.has_parent_path() ? d.parent_path() : "."));
        std::sort(folders.begin(), folders.end());
        folders.erase(std::unique(folders.begin(), folders.end()), folders.end());
        for (const fs::path& folder : folders) {
            const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
            if (fd < 0) continue;  // the rename will fail there and say why
            while (::flock(fd, LOCK_EX) != 0 && errno == EINTR) {
            }
            fds_.push_back(fd);
        }
    }
    FolderLocks(const FolderLocks&) = delete;
    FolderLocks& operator=(const FolderLocks&) = delete;
    ~FolderLocks() {
        for (const int fd : fds_)
            ::close(fd);  // releases the lock
    }

  private:
    std::vector<int> fds_;
};

/// Holds SIGINT/SIGTERM/SIGHUP while the renames run (see remove_temporaries_and_reraise) and
/// delivers a held one after them.
class CommitWindow {
  public:
    CommitWindow() { ++g_committing; }
    CommitWindow(const CommitWindow&) = delete;
    CommitWindow& operator=(const CommitWindow&) = delete;
    ~CommitWindow() {
        if (--g_committing == 0)
            if (const int held = g_held_signal.exchange(0)) remove_temporaries_and_reraise(held);
    }
};

}  // namespace

void check_output_path(const std::string& path) {
    destination_of(path);
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
    std::vector<fs::path> destinations;
    for (const auto& [path, bytes] : files) {
        destinations.push_back(destination_of(path));
        for (std::size_t i = 0; i + 1 < destinations.size(); ++i)
            if (canonical_or_same(destinations[i]) == canonical_or_same(destinations.back()))
                throw OutputError(path + ": written twice (also as " + files[i].first + ")");
    }
    // Stage every output; the Temporary objects remove whatever is left on any exit.
    std::vector<std::unique_ptr<Temporary>> staged;
    for (std::size_t i = 0; i < files.size(); ++i) {
        staged.push_back(std::make_unique<Temporary>(temporary_for(destinations[i], "tmp")));
        write_whole(staged.back()->path(), files[i].second, files[i].first);
    }
    const FolderLocks locks(destinations);
    // A hard link keeps each replaced destination until every rename has succeeded, so that a
    // failed rename can put the earlier ones back; a file system without hard links gets a copy.
    std::vector<std::unique_ptr<Temporary>> backups(files.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
        std::error_code ec;
        if (!fs::exists(fs::symlink_status(destinations[i], ec))) continue;
        backups[i] = std::make_unique<Temporary>(temporary_for(destinations[i], "old"));
        if (::link(destinations[i].c_str(), backups[i]->path().c_str()) != 0 &&
            !fs::copy_file(destinations[i], backups[i]->path(), ec))
            throw OutputError(files[i].first +
                              ": cannot keep the old file while replacing it: " + reason(ec));
    }
    const CommitWindow window;
    for (std::size_t i = 0; i < files.size(); ++i) {
        if (std::rename(staged[i]->path().c_str(), destinations[i].c_str()) == 0) {
            staged[i]->keep();
            continue;
        }
        const std::string why = std::strerror(errno);
        std::string unrestored;
        for (std::size_t j = 0; j < i; ++j) {
            // A backup that cannot be put back stays, under its hidden name, rather than be lost.
            if (backups[j]) backups[j]->keep();
            if (backups[j] ? std::rename(backups[j]->path().c_str(), destinations[j].c_str()) != 0
                           : ::unlink(destinations[j].c_str()) != 0)
                unrestored += "; " + files[j].first + " could not be restored" +
                              (backups[j] ? " (its old bytes are in " + backups[j]->path() + ")"
                                          : std::string());
        }
        throw OutputError(files[i].first + ": cannot move into place: " + why +
                          (unrestored.empty()
                               ? (i > 0 ? " (the outputs written before it were restored)" : "")
                               : unrestored));
    }
}

}  // namespace samplemap
