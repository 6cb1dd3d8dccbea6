#pragma once
// The run's trace: a CSV with one row per robot per logged step,
//   t, robot, x, y, theta, v, omega, alpha_c, alpha_m, alpha_y,
//   mass_c, mass_m, mass_y, cx_c, cy_c, cx_m, cy_m, cx_y, cy_y
// (t in s; x, y, cx_*, cy_* in m; theta in rad; v in m/s; omega in rad/s;
// masses dimensionless). Poses, masses and centroids are those at the step's
// start, before moving; v and omega the commands of that step. Fields of a
// pigment the robot lacks are empty. Numbers are printed with 17 significant
// digits, so equal runs give equal files.
// The file is written to a temporary name and renamed by commit(): a run that
// fails leaves no half-written trace behind.

#include "swarmpaint/core/file.hpp"
#include "swarmpaint/sim/simulation.hpp"

#include <cstdio>
#include <string>

namespace swarmpaint::sim {

class TraceWriter {
public:
    // Throws InputError when the file cannot be created.
    explicit TraceWriter(std::string path);
    ~TraceWriter();   // removes the temporary file unless committed
    TraceWriter(const TraceWriter&) = delete;
    TraceWriter& operator=(const TraceWriter&) = delete;

    // Appends the rows of the step just taken (call after Simulation::step()).
    void write(const Simulation& sim);
    // Flushes, closes and renames into place; throws InputError on failure.
    void commit();

private:
    std::string m_path;
    OutputPlace m_place;   // where the trace is written (see core/file.hpp)
    std::FILE* m_file = nullptr;
    std::string m_line;
};

}  // namespace swarmpaint::sim
