#pragma once
// Colour densities: per pigment, a sum of axis-aligned anisotropic Gaussians,
// exactly the paper's
//     phi(q) = K / (2 pi sx sy) * exp(-1/2 ((qx-mx)^2/sx^2 + (qy-my)^2/sy^2)).
// K is the Gaussian's total mass over the whole plane (dimensionless weight);
// the density itself has units 1/m^2.

#include "swarmpaint/core/types.hpp"

#include <array>
#include <optional>
#include <vector>

namespace swarmpaint::coverage {

struct Gaussian {
    Vec2 mean = Vec2::Zero();      // centre, metres
    Vec2 sigma = Vec2::Ones();     // spread along x and y, metres, > 0
    double weight = 1.0;           // K, total mass over the plane, >= 0

    // phi(q), in 1/m^2.
    double operator()(const Vec2& q) const;
};

// The density of one pigment: the sum of its Gaussians.
struct PigmentDensity {
    std::vector<Gaussian> terms;

    double operator()(const Vec2& q) const;
    bool empty() const { return terms.empty(); }
};

// One density per pigment, in C, M, Y order.
using DensityField = std::array<PigmentDensity, kPigmentCount>;

// The mass centre of all pigments' Gaussians together (means weighted by K),
// metres; nothing when the field has no mass.
std::optional<Vec2> massCentre(const DensityField& field);

}  // namespace swarmpaint::coverage
