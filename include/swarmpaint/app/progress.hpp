#pragma once
// A one-line progress bar on stderr for long jobs, drawn only when stderr is
// a terminal (so logs and CI output stay clean), at most ~10 times a second.

#include <chrono>
#include <string>

namespace swarmpaint::app {

class ProgressBar {
public:
    ProgressBar(std::string label, double total, bool enabled);
    ~ProgressBar();
    // `done` in the same unit as total (e.g. simulated seconds).
    void update(double done);
    // Clears the bar's line.
    void finish();

private:
    std::string m_label;
    double m_total;
    bool m_enabled;
    bool m_drawn = false;
    std::chrono::steady_clock::time_point m_start;
    std::chrono::steady_clock::time_point m_lastDraw;
};

// True when stderr is a terminal.
bool stderrIsTerminal();

// The bar's text for `fraction` (0..1) done after `elapsedSeconds`: label,
// bar, percent and the time left, extrapolated from the pace so far. The
// first moments (under 1 s or 2 % done) say "estimating": a job's start
// (reading a file, allocating) says little about its pace.
std::string formatProgress(const std::string& label, double fraction, double elapsedSeconds);

}  // namespace swarmpaint::app
