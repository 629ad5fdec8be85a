#include "mrpt/isolated_decoding.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>
#include <stdexcept>
#include <string_view>

#include "samplemap/io/input_error.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SAMPLEMAP_ADDRESS_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define SAMPLEMAP_ADDRESS_SANITIZER 1
#endif
#ifdef SAMPLEMAP_ADDRESS_SANITIZER
#include <sanitizer/common_interface_defs.h>
#endif

namespace samplemap::mrpt_adapter {
namespace {

// --- the ScanLog as the child sends it: counts as u64, numbers as their bytes ------------------

void put_u64(std::string& out, std::uint64_t v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void put_text(std::string& out, const std::string& text) {
    put_u64(out, text.size());
    out += text;
}
void put_doubles(std::string& out, const std::vector<double>& values) {
    put_u64(out, values.size());
    if (!values.empty())  // an empty vector's data() may be null
        out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
}
void put_pose(std::string& out, const Pose2& p) {
    for (const double v : {p.x, p.y, p.theta})
        out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

std::string encode(const ScanLog& log) {
    std::string out;
    put_text(out, log.source);
    put_text(out, log.format);
    put_u64(out, log.warnings.size());
    for (const std::string& w : log.warnings)
        put_text(out, w);
    put_u64(out, log.scans.size());
    for (const Scan& s : log.scans) {
        put_pose(out, s.robot_pose);
        put_pose(out, s.sensor_pose);
        put_doubles(out, s.angles);
        put_doubles(out, s.ranges);
    }
    return out;
}

// Reads what encode() wrote; the bytes come from our own child, so a mismatch is a bug.
class Decoder {
  public:
    explicit Decoder(std::string_view bytes) : bytes_(bytes) {}

    ScanLog log() {
        ScanLog log;
        log.source = text();
        log.format = text();
        log.warnings.resize(count(sizeof(std::uint64_t)));
        for (std::string& w : log.warnings)
            w = text();
        log.scans.resize(count(6 * sizeof(double) + 2 * sizeof(std::uint64_t)));
        for (Scan& s : log.scans) {
            s.robot_pose = pose();
            s.sensor_pose = pose();
            s.angles = doubles();
            s.ranges = doubles();
        }
        if (at_ != bytes_.size()) fail();
        return log;
    }

  private:
    [[noreturn]] static void fail() {
        throw std::logic_error("the MRPT decoding child sent a malformed log");
    }
    void take(void* to, std::size_t n) {
        if (n > bytes_.size() - at_) fail();
        if (n == 0) return;  // `to` may be an empty vector's null data()
        std::memcpy(to, bytes_.data() + at_, n);
        at_ += n;
    }
    // A count of items of at least `item_bytes` each, checked against the bytes left.
    std::size_t count(std::size_t item_bytes) {
        std::uint64_t n = 0;
        take(&n, sizeof n);
        if (n > (bytes_.size() - at_) / item_bytes) fail();
        return static_cast<std::size_t>(n);
    }
    std::string text() {
        std::string t(count(1), '\0');
        take(t.data(), t.size());
        return t;
    }
    std::vector<double> doubles() {
        std::vector<double> v(count(sizeof(double)));
        take(v.data(), v.size() * sizeof(double));
        return v;
    }
    Pose2 pose() {
        Pose2 p;
        for (double* v : {&p.x, &p.y, &p.theta})
            take(v, sizeof *v);
        return p;
    }

    std::string_view bytes_;
    std::size_t at_ = 0;
};

// --- the child -----------------------------------------------------------------------------------

// What the child's message starts with.
enum Outcome : char { kLog = 'L', kInputError = 'E', kOutOfMemory = 'M', kOtherError = 'X' };

void write_all(int fd, const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;  // the parent has gone; nothing to tell
        done += static_cast<std::size_t>(n);
    }
}

// The child's progress, for its crash handler.
DecodeProgress* crashing_child = nullptr;

// Notes errno and returns; the handler is reset (SA_RESETHAND), so the faulting instruction
// runs again and ends the child with the signal.
void note_errno(int) {
    if (crashing_child) crashing_child->errno_at_crash = errno;
}

[[noreturn]] void run_child(const std::function<ScanLog(DecodeProgress&)>& decode,
                            DecodeProgress& progress, int result_fd, int output_fd,
                            rlim_t address_space) {
    ::dup2(output_fd, STDOUT_FILENO);
    ::dup2(output_fd, STDERR_FILENO);
    // A crash ends the child as the signal itself: not in a handler inherited from the host (a
    // fuzzer's or a sanitizer's would report the host's input as its own crash), no core file.
    crashing_child = &progress;
    struct sigaction note {};
    note.sa_handler = note_errno;
    note.sa_flags = SA_RESETHAND | SA_NODEFER;
    for (const int s : {SIGSEGV, SIGBUS, SIGILL, SIGFPE})
        ::sigaction(s, &note, nullptr);
    struct sigaction default_action {};
    default_action.sa_handler = SIG_DFL;
    ::sigaction(SIGABRT, &default_action, nullptr);
#ifdef SAMPLEMAP_ADDRESS_SANITIZER
    // A sanitizer's report (e.g. of memory refused by the limit) then ends the child without
    // the death callback a fuzzer registers in the host.
    __sanitizer_set_death_callback([] {});
#endif
    const rlimit no_core{0, 0};
    ::setrlimit(RLIMIT_CORE, &no_core);
    const rlimit memory{address_space, address_space};
    ::setrlimit(RLIMIT_AS, &memory);

    std::string message;
    errno = 0;
    try {
        message = static_cast<char>(kLog) + encode(decode(progress));
    } catch (const InputError& e) {
        message = static_cast<char>(kInputError) + std::string(e.what());
    } catch (const std::bad_alloc&) {
        message = static_cast<char>(kOutOfMemory);
    } catch (const std::exception& e) {
        message = static_cast<char>(kOtherError) + std::string(e.what());
    }
    write_all(result_fd, message);
    // No exit handlers or stream flushes: they belong to the parent's state, copied here.
    ::_exit(0);
}

// --- the parent ----------------------------------------------------------------------------------

// The address space this process holds now, bytes.
std::uint64_t address_space_in_use() {
    std::FILE* statm = std::fopen("/proc/self/statm", "r");
    unsigned long long pages = 0;
    if (statm) {
        if (std::fscanf(statm, "%llu", &pages) != 1) pages = 0;
        std::fclose(statm);
    }
    return pages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

// The child's messages, read as they come until it closes the pipe or time runs out.
bool read_until_closed(int fd, std::chrono::steady_clock::time_point deadline, std::string& bytes) {
    char buffer[1 << 16];
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) return false;
        pollfd p{fd, POLLIN, 0};
        const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
        if (ready < 0 && errno != EINTR)
            throw std::runtime_error("poll on the MRPT decoder failed");
        if (ready <= 0) continue;
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return true;
        bytes.append(buffer, static_cast<std::size_t>(n));
    }
}

// The last bytes the child printed (MRPT's dumps, a sanitizer's or the C++ runtime's report).
std::string tail_of(int fd) {
    const off_t size = ::lseek(fd, 0, SEEK_END);
    const off_t from = std::max<off_t>(0, size - (1 << 16));
    std::string text(static_cast<std::size_t>(size - from), '\0');
    const ssize_t n = ::pread(fd, text.data(), text.size(), from);
    text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    return text;
}

// A child that died of refused memory says so on its way out: the C++ runtime's terminate
// message for an uncaught bad_alloc, or a sanitizer's out-of-memory report.
bool reported_out_of_memory(const std::string& output) {
    for (const char* sign : {"bad_alloc", "out of memory", "allocation-size-too-big",
                             "failed to allocate", "exceeds maximum supported size"})
        if (output.find(sign) != std::string::npos) return true;
    return false;
}

std::string signal_name(int s) {
    switch (s) {
        case SIGSEGV:
            return "SIGSEGV";
        case SIGBUS:
            return "SIGBUS";
        case SIGILL:
            return "SIGILL";
        case SIGFPE:
            return "SIGFPE";
        case SIGABRT:
            return "SIGABRT";
        case SIGKILL:
            return "SIGKILL";
        default:
            return "signal " + std::to_string(s);
    }
}

class Descriptor {
  public:
    explicit Descriptor(int fd = -1) : fd_(fd) {}
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    ~Descriptor() { close(); }
    int get() const { return fd_; }
    void close() {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
    }

  private:
    int fd_;
};

// A legitimate file may need more than a small budget, so this is not called corrupt.
InputError out_of_memory(const std::string& path, const DecodeLimits& limits,
                         const DecodeProgress& progress) {
    return InputError::at(path, "MRPT's deserialiser would need more memory than the budget of " +
                                    std::to_string(limits.budget_bytes >> 20) + " MiB " +
                                    decoding_position(progress) +
                                    ": a corrupt size, or raise the memory budget");
}

}  // namespace

std::string decoding_position(const DecodeProgress& p) {
    if (p.object == 0) return "before its first object";
    return "in object " + std::to_string(p.object) + " (class " + p.class_name + ", from byte " +
           std::to_string(p.from_byte) + ")";
}

ScanLog decode_in_child(const std::function<ScanLog(DecodeProgress&)>& decode,
                        const DecodeLimits& limits, const std::string& path) {
    void* shared = ::mmap(nullptr, sizeof(DecodeProgress), PROT_READ | PROT_WRITE,
                          MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (shared == MAP_FAILED) throw std::runtime_error("cannot map memory for the MRPT decoder");
    const std::unique_ptr<void, void (*)(void*)> unmap(
        shared, [](void* p) { ::munmap(p, sizeof(DecodeProgress)); });
    DecodeProgress& progress = *new (shared) DecodeProgress{};

    int pipe_fds[2];
    if (::pipe2(pipe_fds, O_CLOEXEC) != 0)
        throw std::runtime_error("cannot open a pipe to the MRPT decoder");
    Descriptor result_in(pipe_fds[0]), result_out(pipe_fds[1]);
    const Descriptor output(::memfd_create("mrpt-decoder-output", MFD_CLOEXEC));
    if (output.get() < 0) throw std::runtime_error("cannot capture the MRPT decoder's output");
    const rlim_t address_space =
        address_space_in_use() + limits.budget_bytes + limits.content_bytes;
    const auto deadline =
        std::chrono::steady_clock::now() +
        std::chrono::milliseconds(static_cast<long long>(std::ceil(limits.seconds * 1000)));

    const pid_t child = ::fork();
    if (child < 0) throw std::runtime_error("cannot fork the MRPT decoder");
    if (child == 0) run_child(decode, progress, result_out.get(), output.get(), address_space);
    result_out.close();

    std::string message;
    bool in_time = false;
    try {
        in_time = read_until_closed(result_in.get(), deadline, message);
    } catch (...) {
        ::kill(child, SIGKILL);
        ::waitpid(child, nullptr, 0);
        throw;
    }
    if (!in_time) ::kill(child, SIGKILL);
    int status = 0;
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }

    const std::string problem = "corrupt MRPT archive: MRPT's deserialiser ";
    if (!in_time) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%.0f", limits.seconds);
        throw InputError::at(
            path, problem + "took more than " + seconds + " s " + decoding_position(progress));
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !message.empty()) {
        const std::string_view text = std::string_view(message).substr(1);
        switch (message[0]) {
            case kLog:
                return Decoder(text).log();
            case kInputError:
                throw InputError(std::string(text));
            case kOutOfMemory:
                throw out_of_memory(path, limits, progress);
            default:
                throw std::runtime_error(std::string(text));
        }
    }
    const bool crash_signal =
        WIFSIGNALED(status) && WTERMSIG(status) != SIGABRT && WTERMSIG(status) != SIGKILL;
    if (crash_signal ? progress.errno_at_crash == ENOMEM
                     : reported_out_of_memory(tail_of(output.get())))
        throw out_of_memory(path, limits, progress);
    if (WIFSIGNALED(status))
        throw InputError::at(path, problem + "crashed (" + signal_name(WTERMSIG(status)) + ") " +
                                       decoding_position(progress));
    throw InputError::at(path, problem + "stopped with exit status " +
                                   std::to_string(WEXITSTATUS(status)) + " " +
                                   decoding_position(progress));
}

}  // namespace samplemap::mrpt_adapter
