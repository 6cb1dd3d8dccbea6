#include "swarmpaint/sim/trace.hpp"

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/file.hpp"

#include <cerrno>
#include <cstring>

namespace swarmpaint::sim {
namespace {

void appendNumber(std::string& line, double x) {
    char buf[40];
    const int n = std::snprintf(buf, sizeof buf, "%.17g", x);
    line.append(buf, static_cast<std::size_t>(n));
}

}  // namespace

TraceWriter::TraceWriter(std::string path) : m_path(std::move(path)) {
    m_place = outputPlace(m_path);
    m_file = openOutputFile(m_place);
    if (!m_file) {
        const int error = errno;
        discardOutput(m_place);
        throw InputError(m_path, "", std::string("cannot write the trace: ") + std::strerror(error));
    }
    static const char header[] =
        "t,robot,x,y,theta,v,omega,alpha_c,alpha_m,alpha_y,mass_c,mass_m,mass_y,cx_c,cy_c,cx_m,cy_m,cx_y,cy_y\n";
    std::fputs(header, m_file);
}

TraceWriter::~TraceWriter() {
    if (m_file) {
        std::fclose(m_file);
        discardOutput(m_place);
    }
}

void TraceWriter::write(const Simulation& sim) {
    const double t = static_cast<double>(sim.stepIndex() - 1) * sim.scenario().dt;
    const auto& poses = sim.posesBefore();
    const auto& cov = sim.coverage();
    const auto& cmd = sim.commands();
    const auto& eq = sim.equipment();
    for (std::size_t i = 0; i < poses.size(); ++i) {
        m_line.clear();
        appendNumber(m_line, t);
        m_line += ',';
        m_line += std::to_string(i);
        for (double x : {poses[i].position.x(), poses[i].position.y(), poses[i].heading, cmd[i].speed, cmd[i].turnRate}) {
            m_line += ',';
            appendNumber(m_line, x);
        }
        for (int j = 0; j < kPigmentCount; ++j) {
            m_line += ',';
            if (eq[i].has(j)) appendNumber(m_line, cov[i].alpha[static_cast<std::size_t>(j)]);
        }
        for (int j = 0; j < kPigmentCount; ++j) {
            m_line += ',';
            if (eq[i].has(j)) appendNumber(m_line, cov[i].mass[static_cast<std::size_t>(j)]);
        }
        for (int j = 0; j < kPigmentCount; ++j) {
            const Vec2& c = cov[i].centroid[static_cast<std::size_t>(j)];
            m_line += ',';
            if (eq[i].has(j)) appendNumber(m_line, c.x());
            m_line += ',';
            if (eq[i].has(j)) appendNumber(m_line, c.y());
        }
        m_line += '\n';
        std::fwrite(m_line.data(), 1, m_line.size(), m_file);
    }
}

void TraceWriter::commit() {
    if (!m_file) return;
    const bool ok = std::ferror(m_file) == 0;
    const bool closed = std::fclose(m_file) == 0;
    m_file = nullptr;
    if (!ok || !closed) {
        discardOutput(m_place);
        throw InputError(m_path, "", "error while writing the trace (disk full?)");
    }
    if (const int error = commitOutput(m_place)) {
        throw InputError(m_path, "", std::string("cannot move the trace into place: ") + std::strerror(error));
    }
}

}  // namespace swarmpaint::sim
