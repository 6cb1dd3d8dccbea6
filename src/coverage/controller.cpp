#include "swarmpaint/coverage/controller.hpp"

#include "swarmpaint/core/assert.hpp"

#include <limits>

namespace swarmpaint::coverage {

CoverageController::CoverageController(ControllerDef def, std::vector<PigmentSet> equipment)
    : m_def(def), m_equipment(std::move(equipment)) {
    rebuildCarriers();
}

void CoverageController::setEquipment(std::vector<PigmentSet> equipment) {
    m_equipment = std::move(equipment);
    rebuildCarriers();
}

void CoverageController::rebuildCarriers() {
    for (int j = 0; j < kPigmentCount; ++j) {
        auto& list = m_carriers[static_cast<std::size_t>(j)];
        list.clear();
        for (std::size_t i = 0; i < m_equipment.size(); ++i) {
            if (m_equipment[i].has(j)) list.push_back(static_cast<int>(i));
        }
    }
}

void CoverageController::compute(std::span<const Vec2> positions, const DensityField& field,
                                 const Rect& canvas, std::vector<RobotCoverage>& out) {
    SP_ASSERT(positions.size() == m_equipment.size(), "one position per robot");
    const std::size_t n = positions.size();
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        RobotCoverage& rc = out[i];
        rc.control.setZero();
        rc.mass.fill(0.0);
        for (auto& c : rc.centroid) c = positions[i];
        rc.alpha.fill(0.0);
    }

    for (int j = 0; j < kPigmentCount; ++j) {
        const auto ju = static_cast<std::size_t>(j);
        const auto& carriers = m_carriers[ju];
        m_sites.clear();
        for (int i : carriers) m_sites.push_back(positions[static_cast<std::size_t>(i)]);
        BoundedVoronoi& vor = m_partitions[ju];
        vor.compute(m_sites, canvas);
        for (std::size_t k = 0; k < carriers.size(); ++k) {
            const auto i = static_cast<std::size_t>(carriers[k]);
            const Polygon& cell = vor.cell(k);
            CellMoments m = field[ju].empty() || cell.empty() ? CellMoments{} : integrate(cell, field[ju]);
            // Robots at one position share its cell: each gets an equal part
            // of the mass, with the same centroid.
            const double share = 1.0 / vor.shareOf(k);
            m.mass *= share;
            m.firstMoment *= share;
            RobotCoverage& rc = out[i];
            rc.mass[ju] = m.mass;
            // An empty or massless cell pulls nowhere: report the cell's own
            // centre (or the robot's position when the cell is empty).
            rc.centroid[ju] = m.centroid(cell.empty() ? positions[i] : geometricCentroid(cell));
            if (m.mass > 0.0) rc.control += m.mass * (rc.centroid[ju] - positions[i]);
        }
    }

    for (std::size_t i = 0; i < n; ++i) {
        RobotCoverage& rc = out[i];
        rc.control *= m_def.gain;
        double total = 0.0;
        for (int j = 0; j < kPigmentCount; ++j) total += rc.mass[static_cast<std::size_t>(j)];
        const int carried = m_equipment[i].count();
        for (int j = 0; j < kPigmentCount; ++j) {
            const auto ju = static_cast<std::size_t>(j);
            if (!m_equipment[i].has(j)) continue;
            // With no mass at all the robot paints an even mix of what it carries.
            rc.alpha[ju] = total > 0.0 ? rc.mass[ju] / total : 1.0 / carried;
        }
    }
}

double locationalCost(std::span<const Vec2> positions, std::span<const PigmentSet> equipment,
                      const DensityField& field, const Rect& canvas, int resolution) {
    const double dx = canvas.width() / resolution;
    const double dy = canvas.height() / resolution;
    double cost = 0.0;
    for (int j = 0; j < kPigmentCount; ++j) {
        const auto& density = field[static_cast<std::size_t>(j)];
        if (density.empty()) continue;
        for (int iy = 0; iy < resolution; ++iy) {
            for (int ix = 0; ix < resolution; ++ix) {
                const Vec2 q(canvas.min.x() + (ix + 0.5) * dx, canvas.min.y() + (iy + 0.5) * dy);
                double best = std::numeric_limits<double>::infinity();
                for (std::size_t i = 0; i < positions.size(); ++i) {
                    if (equipment[i].has(j)) best = std::min(best, (q - positions[i]).squaredNorm());
                }
                if (best < std::numeric_limits<double>::infinity()) cost += best * density(q) * dx * dy;
            }
        }
    }
    return cost;
}

}  // namespace swarmpaint::coverage
