#pragma once
// Unicycle robots driven by a desired planar velocity u (from coverage).
//
// The paper turns u into forward speed and turn rate with 1/L as the
// angular-velocity scale:
//     v     =        [ cos θ,  sin θ] · u          [m/s]
//     omega = (1/L) [-sin θ,  cos θ] · u          [rad/s]
// (the near-identity diffeomorphism: a point L metres ahead of the robot
// follows u). Small L turns sharply and responds fast; large L gives smooth,
// round trails. Both outputs are saturated at the robot's limits.

#include "swarmpaint/core/types.hpp"

namespace swarmpaint::robots {

struct UnicycleLimits {
    double maxSpeed = 4.0;        // |v| limit, m/s (the authors' simulator: 4)
    double maxTurnRate = 30.0;    // |omega| limit, rad/s (the authors' simulator: 30)
};

struct UnicycleCommand {
    double speed = 0.0;           // v, m/s, along the heading (negative: backwards)
    double turnRate = 0.0;        // omega, rad/s, counter-clockwise positive
};

struct Pose {
    Vec2 position = Vec2::Zero(); // metres
    double heading = 0.0;         // θ, radians from +x, counter-clockwise, in (-π, π]
};

// L in metres, > 0.
UnicycleCommand toUnicycle(const Vec2& u, double heading, double L, const UnicycleLimits& limits);

// Exact integration of a constant (v, omega) over dt seconds (an arc of a
// circle, or a straight line when omega = 0). Used without physics and as
// the reference for the physics world.
Pose integrateUnicycle(const Pose& pose, const UnicycleCommand& cmd, double dt);

// Wraps an angle into (-π, π].
double wrapAngle(double radians);

}  // namespace swarmpaint::robots
