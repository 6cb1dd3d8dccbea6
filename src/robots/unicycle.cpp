#include "swarmpaint/robots/unicycle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarmpaint::robots {

UnicycleCommand toUnicycle(const Vec2& u, double heading, double L, const UnicycleLimits& limits) {
    const double c = std::cos(heading);
    const double s = std::sin(heading);
    UnicycleCommand cmd;
    cmd.speed = std::clamp(c * u.x() + s * u.y(), -limits.maxSpeed, limits.maxSpeed);
    cmd.turnRate = std::clamp((-s * u.x() + c * u.y()) / L, -limits.maxTurnRate, limits.maxTurnRate);
    return cmd;
}

Pose integrateUnicycle(const Pose& pose, const UnicycleCommand& cmd, double dt) {
    Pose out;
    const double dtheta = cmd.turnRate * dt;
    const double theta = pose.heading;
    if (std::abs(dtheta) < 1e-9) {
        // Straight line (second-order term of the arc kept for continuity).
        const double mid = theta + 0.5 * dtheta;
        out.position = pose.position + cmd.speed * dt * Vec2(std::cos(mid), std::sin(mid));
    } else {
        // Arc of radius v/omega: x += (v/omega)(sin(θ+dθ) - sin θ), y -= (v/omega)(cos(θ+dθ) - cos θ).
        const double r = cmd.speed / cmd.turnRate;
        out.position = pose.position +
                       r * Vec2(std::sin(theta + dtheta) - std::sin(theta), -(std::cos(theta + dtheta) - std::cos(theta)));
    }
    out.heading = wrapAngle(theta + dtheta);
    return out;
}

double wrapAngle(double radians) {
    constexpr double twoPi = 2.0 * std::numbers::pi;
    double a = std::fmod(radians, twoPi);
    if (a <= -std::numbers::pi) a += twoPi;
    if (a > std::numbers::pi) a -= twoPi;
    return a;
}

}  // namespace swarmpaint::robots
