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
    const double elapsed = std::chrono::duration<double>(now - m_start).count();
    std::fprintf(stderr, "\r%s", formatProgress(m_label, done / m_total, elapsed).c_str());
    std::fflush(stderr);
    m_drawn = true;
}

std::string formatProgress(const std::string& label, double fraction, double elapsedSeconds) {
    const double frac = std::clamp(fraction, 0.0, 1.0);
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(frac * kWidth);
    std::string bar(kWidth, '.');
    std::fill_n(bar.begin(), filled, '#');
    char left[48] = "estimating";
    if (frac >= 1.0) {
        std::snprintf(left, sizeof left, "done");
    } else if (elapsedSeconds >= 1.0 && frac >= 0.02) {
        const double eta = elapsedSeconds * (1.0 - frac) / frac;   // s
        if (eta < 90.0) {
            std::snprintf(left, sizeof left, "%.0f s left", eta);
        } else {
            std::snprintf(left, sizeof left, "%.0f min left", eta / 60.0);
        }
    }
    char text[256];
    std::snprintf(text, sizeof text, "%s [%s] %3d%%  %s  ", label.c_str(), bar.c_str(), static_cast<int>(frac * 100.0), left);
    return text;
}

void ProgressBar::finish() {
    if (m_enabled && m_drawn) {
        std::fprintf(stderr, "\r\033[K");
        std::fflush(stderr);
    }
    m_drawn = false;
}

}  // namespace swarmpaint::app
