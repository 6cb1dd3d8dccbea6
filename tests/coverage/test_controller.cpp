// The heterogeneous coverage control law and the pigment proportions.
#include "swarmpaint/coverage/controller.hpp"

#include <gtest/gtest.h>

#include <random>

namespace swarmpaint::coverage {
namespace {

const Rect kCanvas{Vec2(0, 0), Vec2(20, 20)};

DensityField singleGaussian(int pigment, Vec2 mean, double sigma, double K = 1.0) {
    DensityField f;
    f[static_cast<std::size_t>(pigment)].terms.push_back(Gaussian{mean, Vec2(sigma, sigma), K});
    return f;
}

std::vector<PigmentSet> all(std::size_t n, const char* letters) {
    return std::vector<PigmentSet>(n, *PigmentSet::parse(letters));
}

// Single-integrator steps x += dt * u, the law the controller is a gradient of.
void integrate(CoverageController& c, std::vector<Vec2>& x, const DensityField& f, double dt, int steps) {
    std::vector<RobotCoverage> out;
    for (int k = 0; k < steps; ++k) {
        c.compute(x, f, kCanvas, out);
        for (std::size_t i = 0; i < x.size(); ++i) x[i] += dt * out[i].control;
    }
}

TEST(CoverageController, OneRobotHeadsForTheMean) {
    const Vec2 mean(13.0, 7.0);
    const DensityField f = singleGaussian(0, mean, 1.0, 10.0);   // 7 sigma from every border
    CoverageController c({1.0}, all(1, "C"));
    std::vector<Vec2> x{Vec2(2.0, 18.0)};
    std::vector<RobotCoverage> out;
    c.compute(x, f, kCanvas, out);
    // u points at the mean (the whole canvas is the cell; mean far from the borders).
    const Vec2 dir = (mean - x[0]).normalized();
    EXPECT_NEAR(out[0].control.normalized().dot(dir), 1.0, 1e-9);
    EXPECT_NEAR(out[0].mass[0], 10.0, 1e-6);
    integrate(c, x, f, 0.05, 400);
    EXPECT_NEAR((x[0] - mean).norm(), 0.0, 1e-6);   // metres
}

TEST(CoverageController, UniformDensityGivesGeometricCentroid) {
    // sigma = 1e4 m over a 20 m canvas: flat to 1e-6 relative.
    const DensityField f = singleGaussian(1, Vec2(10, 10), 1e4);
    std::vector<Vec2> x{Vec2(3, 3), Vec2(15, 4), Vec2(9, 16), Vec2(17, 17)};
    CoverageController c({1.0}, all(x.size(), "M"));
    std::vector<RobotCoverage> out;
    c.compute(x, f, kCanvas, out);
    for (std::size_t i = 0; i < x.size(); ++i) {
        const Vec2 g = geometricCentroid(c.partition(1).cell(i));
        EXPECT_NEAR((out[i].centroid[1] - g).norm(), 0.0, 1e-6 * 20.0);
    }
}

DensityField threeColourField() {
    DensityField f;
    f[0].terms = {Gaussian{Vec2(5, 5), Vec2(2, 3), 30.0}, Gaussian{Vec2(15, 12), Vec2(1.5, 1.5), 20.0}};
    f[1].terms = {Gaussian{Vec2(12, 6), Vec2(3, 2), 25.0}};
    f[2].terms = {Gaussian{Vec2(8, 15), Vec2(2.5, 2.5), 40.0}, Gaussian{Vec2(16, 4), Vec2(1, 4), 10.0}};
    return f;
}

TEST(CoverageController, LocationalCostNeverIncreases) {
    const DensityField f = threeColourField();
    std::vector<PigmentSet> eq;
    for (const char* s : {"CM", "MY", "CY", "CM", "MY", "CY"}) eq.push_back(*PigmentSet::parse(s));
    std::vector<Vec2> x;
    for (int i = 0; i < 6; ++i) x.emplace_back(20.0 * (i + 0.5) / 6.0, 10.0);   // the authors' line
    CoverageController c({1.0}, eq);
    double previous = locationalCost(x, eq, f, kCanvas, 300);
    const double initial = previous;
    for (int k = 0; k < 40; ++k) {
        integrate(c, x, f, 0.01, 1);
        const double h = locationalCost(x, eq, f, kCanvas, 300);
        EXPECT_LE(h, previous + 1e-9 * initial) << "step " << k;
        previous = h;
    }
    EXPECT_LT(previous, 0.8 * initial);
}

TEST(CoverageController, LloydIterationsReachACentroidalVoronoiConfiguration) {
    const DensityField f = threeColourField();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(1.0, 19.0);
    std::vector<Vec2> x;
    for (int i = 0; i < 8; ++i) x.emplace_back(u(rng), u(rng));
    CoverageController c({1.0}, all(x.size(), "C"));
    std::vector<RobotCoverage> out;
    double residual = 0.0;
    for (int it = 0; it < 4000; ++it) {   // Lloyd converges linearly, slowly near the end
        c.compute(x, f, kCanvas, out);
        residual = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            residual = std::max(residual, (out[i].centroid[0] - x[i]).norm());
            x[i] = out[i].centroid[0];
        }
    }
    EXPECT_LT(residual, 1e-6);   // metres: every robot sits on its cell's centroid
}

TEST(CoverageController, AlphaSplitsMassOverCarriedPigments) {
    const DensityField f = threeColourField();
    std::vector<PigmentSet> eq{*PigmentSet::parse("CMY"), *PigmentSet::parse("C"), *PigmentSet::parse("MY")};
    std::vector<Vec2> x{Vec2(5, 5), Vec2(12, 6), Vec2(8, 15)};
    CoverageController c({1.0}, eq);
    std::vector<RobotCoverage> out;
    c.compute(x, f, kCanvas, out);
    for (std::size_t i = 0; i < x.size(); ++i) {
        double sum = 0.0;
        for (int j = 0; j < 3; ++j) {
            if (!eq[i].has(j)) {
                EXPECT_EQ(out[i].alpha[static_cast<std::size_t>(j)], 0.0);
                EXPECT_EQ(out[i].mass[static_cast<std::size_t>(j)], 0.0);
            }
            sum += out[i].alpha[static_cast<std::size_t>(j)];
        }
        EXPECT_NEAR(sum, 1.0, 1e-12);
    }
    EXPECT_EQ(out[1].alpha[0], 1.0);   // carries only cyan
    const double total = out[0].mass[0] + out[0].mass[1] + out[0].mass[2];
    EXPECT_NEAR(out[0].alpha[1], out[0].mass[1] / total, 1e-12);
}

TEST(CoverageController, MasslessRobotPaintsAnEvenMix) {
    DensityField f;   // nothing anywhere
    CoverageController c({1.0}, all(2, "CY"));
    std::vector<Vec2> x{Vec2(5, 5), Vec2(15, 15)};
    std::vector<RobotCoverage> out;
    c.compute(x, f, kCanvas, out);
    for (const auto& rc : out) {
        EXPECT_EQ(rc.control, Vec2::Zero());
        EXPECT_EQ(rc.alpha[0], 0.5);
        EXPECT_EQ(rc.alpha[2], 0.5);
    }
}

TEST(CoverageController, PigmentNobodyCarriesIsIgnored) {
    const DensityField f = threeColourField();   // has yellow
    CoverageController c({1.0}, all(3, "CM"));
    std::vector<Vec2> x{Vec2(5, 5), Vec2(12, 6), Vec2(8, 15)};
    std::vector<RobotCoverage> out;
    c.compute(x, f, kCanvas, out);
    EXPECT_EQ(c.carriers(2).size(), 0u);
    for (const auto& rc : out) EXPECT_EQ(rc.alpha[2], 0.0);
}

TEST(CoverageController, DuplicateRobotsShareTheirCellsMass) {
    const DensityField f = singleGaussian(0, Vec2(10, 10), 3.0, 12.0);
    CoverageController c({1.0}, all(3, "C"));
    std::vector<Vec2> x{Vec2(4, 4), Vec2(4, 4), Vec2(16, 16)};
    std::vector<RobotCoverage> out;
    c.compute(x, f, kCanvas, out);
    EXPECT_DOUBLE_EQ(out[0].mass[0], out[1].mass[0]);
    EXPECT_EQ(out[0].centroid[0], out[1].centroid[0]);
    EXPECT_NEAR(out[0].mass[0] + out[1].mass[0] + out[2].mass[0], 12.0 * std::pow(std::erf(10.0 / (3.0 * std::sqrt(2.0))), 2), 1e-9);
}

TEST(CoverageController, GainScalesTheControl) {
    const DensityField f = singleGaussian(0, Vec2(10, 10), 3.0, 12.0);
    CoverageController a({1.0}, all(1, "C")), b({2.5}, all(1, "C"));
    std::vector<Vec2> x{Vec2(4, 6)};
    std::vector<RobotCoverage> oa, ob;
    a.compute(x, f, kCanvas, oa);
    b.compute(x, f, kCanvas, ob);
    EXPECT_NEAR((ob[0].control - 2.5 * oa[0].control).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace swarmpaint::coverage
