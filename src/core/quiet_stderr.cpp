#include "swarmpaint/core/quiet_stderr.hpp"

#include <cstdio>
#include <fcntl.h>
#include <mutex>
#include <unistd.h>

namespace swarmpaint {
namespace {

std::mutex g_mutex;
int g_depth = 0;      // live scopes
int g_saved = -1;     // the real stderr while muted

}  // namespace

QuietStderr::QuietStderr() {
    std::lock_guard lock(g_mutex);
    if (g_depth++ > 0) return;
    std::fflush(stderr);
    g_saved = ::dup(2);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (g_saved >= 0 && null >= 0) ::dup2(null, 2);
    if (null >= 0) ::close(null);
}

QuietStderr::~QuietStderr() {
    std::lock_guard lock(g_mutex);
    if (--g_depth > 0) return;
    std::fflush(stderr);
    if (g_saved >= 0) {
        ::dup2(g_saved, 2);
        ::close(g_saved);
        g_saved = -1;
    }
}

}  // namespace swarmpaint
