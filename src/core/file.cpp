#include "swarmpaint/core/file.hpp"

#include "swarmpaint/core/error.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace swarmpaint {

void requireInputFile(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) throw InputError(path, "", "no such file");
    if (fs::is_directory(status)) throw InputError(path, "", "is a directory, not a file");
    if (!fs::is_regular_file(status)) {
        throw InputError(path, "", "is a pipe or device, not a file; save the data to a file and give its name");
    }
}

std::string readTextFile(const std::string& path) {
    requireInputFile(path);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open file for reading");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw InputError(path, "", "read error");
    return ss.str();
}

namespace {

// The tracked temporaries, readable from a signal handler: fixed slots, a
// slot's name published by `state` (0 free, 1 being written, 2 ready).
constexpr std::size_t kSlots = 32;
constexpr std::size_t kPathBytes = 4096;
struct Slot {
    std::atomic<int> state{0};
    char path[kPathBytes];
};
Slot g_slots[kSlots];

extern "C" void removeTemporariesAndDie(int signal) {
    for (Slot& slot : g_slots) {
        if (slot.state.load() == 2) ::unlink(slot.path);
    }
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

}  // namespace

void trackTemporary(const std::string& path) {
    if (path.size() >= kPathBytes) return;
    for (Slot& slot : g_slots) {
        int expected = 0;
        if (!slot.state.compare_exchange_strong(expected, 1)) continue;
        std::memcpy(slot.path, path.c_str(), path.size() + 1);
        slot.state.store(2);
        return;
    }
}

void untrackTemporary(const std::string& path) {
    // Names are compared while the slot stays readable to the handler; only
    // the one that matches is freed (a name is written only into a free slot).
    for (Slot& slot : g_slots) {
        if (slot.state.load() != 2 || path != slot.path) continue;
        int expected = 2;
        if (slot.state.compare_exchange_strong(expected, 0)) return;
    }
}

void removeTemporariesOnSignals() {
    static const bool installed = [] {
        for (int s : {SIGINT, SIGTERM, SIGHUP}) {
            struct sigaction action {};
            action.sa_handler = removeTemporariesAndDie;
            sigemptyset(&action.sa_mask);
            // A signal that was ignored when we started (nohup) stays ignored.
            struct sigaction old {};
            if (::sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
            ::sigaction(s, &action, nullptr);
        }
        return true;
    }();
    (void)installed;
}

namespace {

// /dev/stdout, /dev/fd/3, /proc/self/fd/1: the name of a descriptor some
// program (or a shell's redirection) holds open.
bool namesADescriptor(const std::filesystem::path& p) {
    const std::string s = std::filesystem::absolute(p).lexically_normal().string();
    if (s == "/dev/stdout" || s == "/dev/stderr" || s == "/dev/stdin" || s.rfind("/dev/fd/", 0) == 0) return true;
    return s.rfind("/proc/", 0) == 0 && s.find("/fd/") != std::string::npos;
}

}  // namespace

OutputPlace resolveOutput(const std::string& path) {
    namespace fs = std::filesystem;
    OutputPlace place;
    place.target = path;
    std::error_code ec;
    const auto direct = [&] {
        place.direct = true;
        place.target = place.temporary = path;   // opened by the name given; the kernel follows it
        return place;
    };
    // What the name ends at, as the kernel follows it: a device, pipe or socket.
    const fs::file_status end = fs::status(path, ec);
    if (fs::exists(end) && !fs::is_regular_file(end) && !fs::is_directory(end)) return direct();
    // The file a link names, through a chain of links (a dangling link names a
    // new file). A descriptor's name on the way (stdout redirected into a
    // file) is written into, never replaced: the file is the shell's.
    for (int hops = 0; hops < 40; ++hops) {
        if (namesADescriptor(place.target)) return direct();
        if (!fs::is_symlink(fs::symlink_status(place.target, ec))) break;
        fs::path next = fs::read_symlink(place.target, ec);
        if (ec) break;
        if (next.is_relative()) next = fs::path(place.target).parent_path() / next;
        place.target = next.string();
    }
    return place;
}

int openOutput(const OutputPlace& place) {
    // Written into: appended, so a file behind a redirection (">> log") keeps
    // what it had; a fresh temporary otherwise, never one that exists.
    return place.direct ? ::open(place.temporary.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC)
                        : ::open(place.temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
}

std::FILE* openOutputFile(const OutputPlace& place) {
    const int fd = openOutput(place);
    if (fd < 0) return nullptr;
    std::FILE* file = ::fdopen(fd, "wb");   // "w" here does not truncate: the descriptor's flags stand
    if (!file) {
        const int error = errno;
        ::close(fd);
        errno = error;
    }
    return file;
}

bool isStandardOutput(const std::string& path) {
    struct stat a {}, b {};
    if (::stat(path.c_str(), &a) != 0 || ::fstat(STDOUT_FILENO, &b) != 0) return false;
    return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

OutputPlace outputPlace(const std::string& path) {
    OutputPlace place = resolveOutput(path);
    if (place.direct) return place;
    static std::atomic<unsigned> counter{0};
    place.temporary = place.target + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    trackTemporary(place.temporary);
    return place;
}

int commitOutput(const OutputPlace& place) {
    if (place.direct) return 0;
    int error = 0;
    if (std::rename(place.temporary.c_str(), place.target.c_str()) != 0) {
        error = errno;
        ::unlink(place.temporary.c_str());
    }
    untrackTemporary(place.temporary);
    return error;
}

void discardOutput(const OutputPlace& place) {
    if (place.direct) return;
    ::unlink(place.temporary.c_str());
    untrackTemporary(place.temporary);
}

}  // namespace swarmpaint
