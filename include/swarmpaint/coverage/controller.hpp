#pragma once
// The heterogeneous coverage controller (the paper, after Santos et al. 2020):
// for each pigment j, the Voronoi partition of the canvas among the robots
// that carry j; for robot i and pigment j the mass M_i^j and centroid C_i^j of
// phi_j over its cell; the control
//     u_i = k * sum_{j in P(i)} M_i^j (C_i^j - x_i)          [m/s]
// and the pigment proportions alpha_i^j = M_i^j / sum_{k in P(i)} M_i^k.
// It knows nothing of music, robots' dynamics or the canvas.

#include "swarmpaint/coverage/density.hpp"
#include "swarmpaint/coverage/integrals.hpp"
#include "swarmpaint/coverage/voronoi.hpp"
#include "swarmpaint/core/types.hpp"

#include <array>
#include <span>
#include <vector>

namespace swarmpaint::coverage {

struct ControllerDef {
    double gain = 1.0;    // k in u = k * sum M (C - x), 1/s per unit mass
};

struct RobotCoverage {
    Vec2 control = Vec2::Zero();                         // u_i, m/s
    std::array<double, kPigmentCount> mass{};            // M_i^j; 0 for a pigment the robot lacks
    std::array<Vec2, kPigmentCount> centroid{};          // C_i^j, metres; the robot's position where it lacks j
    Cmy alpha{};                                         // pigment proportions, sum 1 over P(i)
};

class CoverageController {
public:
    // `equipment[i]` is the set of pigments robot i carries.
    CoverageController(ControllerDef def, std::vector<PigmentSet> equipment);

    std::size_t robotCount() const { return m_equipment.size(); }
    const std::vector<PigmentSet>& equipment() const { return m_equipment; }
    void setEquipment(std::vector<PigmentSet> equipment);
    void setGain(double gain) { m_def.gain = gain; }

    // Partitions `canvas` per pigment at `positions` and fills `out` (one per robot).
    void compute(std::span<const Vec2> positions, const DensityField& field, const Rect& canvas,
                 std::vector<RobotCoverage>& out);

    // The partition of pigment j from the last compute(), over its carriers.
    const BoundedVoronoi& partition(int pigment) const { return m_partitions[static_cast<std::size_t>(pigment)]; }
    // Robot indices carrying pigment j, in the order of partition(j)'s sites.
    const std::vector<int>& carriers(int pigment) const { return m_carriers[static_cast<std::size_t>(pigment)]; }

private:
    void rebuildCarriers();

    ControllerDef m_def;
    std::vector<PigmentSet> m_equipment;
    std::array<std::vector<int>, kPigmentCount> m_carriers;
    std::array<BoundedVoronoi, kPigmentCount> m_partitions;
    std::vector<Vec2> m_sites;
};

// The locational cost H = sum_j sum_i ∫_{V_i^j} |q - x_i|^2 phi_j(q) dq,
// which the control law descends (u_i = -k/2 dH/dx_i). Evaluated by the
// midpoint rule on a `resolution`² grid over the canvas; for tests and
// diagnostics, not for the control loop.
double locationalCost(std::span<const Vec2> positions, std::span<const PigmentSet> equipment,
                      const DensityField& field, const Rect& canvas, int resolution);

}  // namespace swarmpaint::coverage
