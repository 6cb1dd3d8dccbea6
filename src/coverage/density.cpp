#include "swarmpaint/coverage/density.hpp"

#include <cmath>
#include <numbers>

namespace swarmpaint::coverage {

double Gaussian::operator()(const Vec2& q) const {
    // Standardised offsets (dimensionless).
    const double zx = (q.x() - mean.x()) / sigma.x();
    const double zy = (q.y() - mean.y()) / sigma.y();
    // phi(q) = K / (2 pi sx sy) * exp(-(zx^2 + zy^2) / 2), in 1/m^2.
    return weight / (2.0 * std::numbers::pi * sigma.x() * sigma.y()) * std::exp(-0.5 * (zx * zx + zy * zy));
}

double PigmentDensity::operator()(const Vec2& q) const {
    double sum = 0.0;
    for (const Gaussian& g : terms) {
        sum += g(q);
    }
    return sum;
}

std::optional<Vec2> massCentre(const DensityField& field) {
    Vec2 sum = Vec2::Zero();
    double mass = 0.0;
    for (const auto& density : field) {
        for (const auto& g : density.terms) {
            sum += g.weight * g.mean;
            mass += g.weight;
        }
    }
    if (!(mass > 0.0)) return std::nullopt;
    return Vec2(sum / mass);
}

}  // namespace swarmpaint::coverage
