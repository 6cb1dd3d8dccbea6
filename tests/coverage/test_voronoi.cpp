// Bounded Voronoi partitions, including the cases CGAL treats specially.
#include "swarmpaint/coverage/voronoi.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace swarmpaint::coverage {
namespace {

const Rect kCanvas{Vec2(0, 0), Vec2(20, 10)};
constexpr double kAreaTol = 1e-9;     // m^2, relative to a 200 m^2 canvas
constexpr double kDistTol = 1e-9;     // m

// Sum of cell areas, counting positions shared by several sites once.
double totalArea(const BoundedVoronoi& v, const std::vector<Vec2>& sites) {
    double sum = 0.0;
    for (std::size_t i = 0; i < sites.size(); ++i) sum += area(v.cell(i)) / v.shareOf(i);
    return sum;
}

// Every vertex of cell i is at least as close to site i as to any other site.
void expectVoronoiProperty(const BoundedVoronoi& v, const std::vector<Vec2>& sites) {
    for (std::size_t i = 0; i < sites.size(); ++i) {
        for (const Vec2& q : v.cell(i)) {
            EXPECT_GE(q.x(), kCanvas.min.x() - kDistTol);
            EXPECT_LE(q.x(), kCanvas.max.x() + kDistTol);
            EXPECT_GE(q.y(), kCanvas.min.y() - kDistTol);
            EXPECT_LE(q.y(), kCanvas.max.y() + kDistTol);
            const double own = (q - sites[i]).norm();
            for (std::size_t j = 0; j < sites.size(); ++j) {
                EXPECT_LE(own, (q - sites[j]).norm() + kDistTol) << "cell " << i << " vertex closer to site " << j;
            }
        }
    }
}

TEST(BoundedVoronoi, RandomSitesPartitionTheCanvas) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> ux(0.0, 20.0), uy(0.0, 10.0);
    std::vector<Vec2> sites;
    for (int i = 0; i < 50; ++i) sites.emplace_back(ux(rng), uy(rng));
    BoundedVoronoi v;
    v.compute(sites, kCanvas);
    ASSERT_EQ(v.size(), sites.size());
    EXPECT_NEAR(totalArea(v, sites), 200.0, kAreaTol);
    expectVoronoiProperty(v, sites);
    for (std::size_t i = 0; i < sites.size(); ++i) {
        EXPECT_EQ(v.shareOf(i), 1);
        EXPECT_GT(area(v.cell(i)), 0.0);
    }
}

TEST(BoundedVoronoi, OneSiteOwnsTheWholeCanvas) {
    BoundedVoronoi v;
    const std::vector<Vec2> sites{Vec2(3, 4)};
    v.compute(sites, kCanvas);
    EXPECT_NEAR(area(v.cell(0)), 200.0, kAreaTol);
}

TEST(BoundedVoronoi, NoSitesNoCells) {
    BoundedVoronoi v;
    v.compute({}, kCanvas);
    EXPECT_EQ(v.size(), 0u);
}

TEST(BoundedVoronoi, DuplicateSitesShareTheirCell) {
    const std::vector<Vec2> sites{Vec2(5, 5), Vec2(15, 5), Vec2(5, 5), Vec2(5, 5)};
    BoundedVoronoi v;
    v.compute(sites, kCanvas);
    EXPECT_EQ(v.shareOf(0), 3);
    EXPECT_EQ(v.shareOf(2), 3);
    EXPECT_EQ(v.shareOf(3), 3);
    EXPECT_EQ(v.shareOf(1), 1);
    EXPECT_NEAR(area(v.cell(0)), 100.0, kAreaTol);
    EXPECT_NEAR(area(v.cell(2)), 100.0, kAreaTol);
    EXPECT_NEAR(area(v.cell(1)), 100.0, kAreaTol);
    EXPECT_NEAR(totalArea(v, sites), 200.0, kAreaTol);
}

TEST(BoundedVoronoi, AllSitesDuplicated) {
    const std::vector<Vec2> sites(4, Vec2(1, 1));
    BoundedVoronoi v;
    v.compute(sites, kCanvas);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(v.shareOf(i), 4);
        EXPECT_NEAR(area(v.cell(i)), 200.0, kAreaTol);
    }
}

TEST(BoundedVoronoi, CollinearSitesGiveStrips) {
    // The authors' initial pose: every robot on one horizontal line.
    std::vector<Vec2> sites;
    for (int i = 0; i < 6; ++i) sites.emplace_back(20.0 * (i + 0.5) / 6.0, 5.0);
    std::swap(sites[1], sites[4]);   // input order must not matter
    BoundedVoronoi v;
    v.compute(sites, kCanvas);
    EXPECT_NEAR(totalArea(v, sites), 200.0, kAreaTol);
    expectVoronoiProperty(v, sites);
    for (std::size_t i = 0; i < sites.size(); ++i) EXPECT_NEAR(area(v.cell(i)), 200.0 / 6.0, 1e-9);
}

TEST(BoundedVoronoi, CollinearDiagonalSites) {
    std::vector<Vec2> sites;
    for (int i = 0; i < 5; ++i) sites.emplace_back(2.0 + 3.0 * i, 1.0 + 2.0 * i);
    BoundedVoronoi v;
    v.compute(sites, kCanvas);
    EXPECT_NEAR(totalArea(v, sites), 200.0, kAreaTol);
    expectVoronoiProperty(v, sites);
}

TEST(BoundedVoronoi, CocircularSitesGiveQuadrants) {
    const std::vector<Vec2> sites{Vec2(5, 2.5), Vec2(15, 2.5), Vec2(15, 7.5), Vec2(5, 7.5)};
    BoundedVoronoi v;
    v.compute(sites, kCanvas);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(area(v.cell(i)), 50.0, kAreaTol);
    expectVoronoiProperty(v, sites);
}

TEST(BoundedVoronoi, LatticeOfCocircularQuadruples) {
    std::vector<Vec2> sites;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 5; ++j) sites.emplace_back(1.0 + 2.0 * i, 1.0 + 2.0 * j);
    BoundedVoronoi v;
    v.compute(sites, kCanvas);
    for (std::size_t i = 0; i < sites.size(); ++i) EXPECT_NEAR(area(v.cell(i)), 4.0, 1e-9);
}

TEST(BoundedVoronoi, SitesOnTheBorderAndOutside) {
    const std::vector<Vec2> sites{Vec2(0, 5), Vec2(20, 10), Vec2(-3, 5), Vec2(10, 15), Vec2(10, 5)};
    BoundedVoronoi v;
    v.compute(sites, kCanvas);
    EXPECT_NEAR(totalArea(v, sites), 200.0, kAreaTol);
    expectVoronoiProperty(v, sites);
    // (-3, 5) is hidden behind (0, 5): its cell inside the canvas is empty.
    EXPECT_TRUE(v.cell(2).empty());
}

TEST(BoundedVoronoi, AllSitesOutside) {
    const std::vector<Vec2> sites{Vec2(-5, -5), Vec2(30, 20)};
    BoundedVoronoi v;
    v.compute(sites, kCanvas);
    EXPECT_NEAR(totalArea(v, sites), 200.0, kAreaTol);
}

TEST(BoundedVoronoi, NearlyCoincidentSites) {
    const std::vector<Vec2> sites{Vec2(10, 5), Vec2(10 + 1e-12, 5), Vec2(3, 3)};
    BoundedVoronoi v;
    v.compute(sites, kCanvas);
    EXPECT_NEAR(totalArea(v, sites), 200.0, 1e-6);
}

TEST(BoundedVoronoi, NeighboursAreSymmetric) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ux(0.0, 20.0), uy(0.0, 10.0);
    std::vector<Vec2> sites;
    for (int i = 0; i < 30; ++i) sites.emplace_back(ux(rng), uy(rng));
    BoundedVoronoi v;
    v.compute(sites, kCanvas);
    for (std::size_t i = 0; i < sites.size(); ++i) {
        for (int j : v.neighbours(i)) {
            const auto nb = v.neighbours(static_cast<std::size_t>(j));
            EXPECT_NE(std::find(nb.begin(), nb.end(), static_cast<int>(i)), nb.end());
        }
    }
}

}  // namespace
}  // namespace swarmpaint::coverage
