#include "swarmpaint/app/progress.hpp"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace swarmpaint::app {

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

ProgressBar::ProgressBar(std::string label, double total, bool enabled)
    : m_label(std::move(label)), m_total(total > 0.0 ? total : 1.0), m_enabled(enabled && stderrIsTerminal()),
      m_start(std::chrono::steady_clock::now()), m_lastDraw(m_start) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(double done) {
    if (!m_enabled) return;
    const auto now = std::chrono::steady_clock::now();
    if (m_drawn && now - m_lastDraw < std::chrono::milliseconds(100) && done < m_total) return;
    m_lastDraw = now;
    const double frac = std::clamp(done / m_total, 0.0, 1.0);
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(frac * kWidth);
    char bar[kWidth + 1];
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    const double elapsed = std::chrono::duration<double>(now - m_start).count();
    const double eta = frac > 0.0 ? elapsed * (1.0 - frac) / frac : 0.0;
    std::fprintf(stderr, "\r%s [%s] %3d%%  %.0f s left  ", m_label.c_str(), bar, static_cast<int>(frac * 100.0), eta);
    std::fflush(stderr);
    m_drawn = true;
}

void ProgressBar::finish() {
    if (m_enabled && m_drawn) {
        std::fprintf(stderr, "\r\033[K");
        std::fflush(stderr);
    }
    m_drawn = false;
}

}  // namespace swarmpaint::app
