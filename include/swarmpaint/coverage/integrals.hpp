#pragma once
// Exact integrals of the Gaussian colour densities over convex polygons (the
// Voronoi cells): mass M = ∫ phi dq and first moment ∫ q phi dq, from which the
// centroid C = (∫ q phi dq) / M.
//
// Method (see integrals.cpp for the derivation): in standardised coordinates
// z = ((qx-mx)/sx, (qy-my)/sy) each Gaussian is the standard bivariate normal
// and the polygon stays a convex polygon. Its probability is a sum over edges
// of Owen's T function (polar decomposition around the mean); its first
// moments are, by Green's theorem, line integrals of the normal pdf along the
// edges. Both are integrated along the edges by Gauss–Legendre rules chosen
// for a relative tolerance; cells much smaller than sigma are integrated
// directly over a triangle fan. Mass and first moments (or centroid,
// relative to the cell's size) are within ~1e-10 of the exact values, tiny
// far masses included (down to ~1e-300), and typically within 1e-12.

#include "swarmpaint/coverage/density.hpp"
#include "swarmpaint/coverage/polygon.hpp"

#include <span>

namespace swarmpaint::coverage {

struct CellMoments {
    double mass = 0.0;                     // ∫_cell phi dq, dimensionless
    Vec2 firstMoment = Vec2::Zero();       // ∫_cell q phi dq, metres

    // The centroid, or `fallback` when the mass is zero or not positive.
    Vec2 centroid(const Vec2& fallback) const {
        return mass > 0.0 ? Vec2(firstMoment / mass) : fallback;
    }
    CellMoments& operator+=(const CellMoments& o) {
        mass += o.mass;
        firstMoment += o.firstMoment;
        return *this;
    }
};

// Owen's T function T(h, a) = 1/(2 pi) ∫_0^a exp(-h^2 (1+x^2)/2) / (1+x^2) dx,
// for any real h and a, absolute error below 1e-15.
double owensT(double h, double a);

// Standard normal CDF Phi(x), accurate in both tails (via erfc).
double normalCdf(double x);

// Moments of one Gaussian over a convex counter-clockwise polygon.
CellMoments integrate(const Polygon& cell, const Gaussian& g);

// Moments of a sum of Gaussians over a convex counter-clockwise polygon.
// Gaussians whose mass on the cell is provably below 1e-12 of the rest are
// skipped.
CellMoments integrate(const Polygon& cell, const PigmentDensity& density);

}  // namespace swarmpaint::coverage
