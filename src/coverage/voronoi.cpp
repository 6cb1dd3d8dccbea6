#include "swarmpaint/coverage/voronoi.hpp"

#include "swarmpaint/core/assert.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <numeric>

namespace swarmpaint::coverage {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
using CgalPoint = Kernel::Point_2;

bool lexLess(const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}

}  // namespace

struct BoundedVoronoi::Impl {
    Delaunay triangulation;
    std::vector<std::pair<CgalPoint, int>> points;    // unique sites with their index
    std::vector<int> order;                           // site indices, lexicographic
    std::vector<int> representative;                  // site -> first site at the same position
    std::vector<int> uniqueSites;                     // one index per distinct position, lexicographic
    std::vector<std::vector<int>> adjacency;          // per site (representatives only)
    Polygon scratch;
};

BoundedVoronoi::BoundedVoronoi() : m_impl(std::make_unique<Impl>()) {}
BoundedVoronoi::~BoundedVoronoi() = default;
BoundedVoronoi::BoundedVoronoi(BoundedVoronoi&&) noexcept = default;
BoundedVoronoi& BoundedVoronoi::operator=(BoundedVoronoi&&) noexcept = default;

std::span<const int> BoundedVoronoi::neighbours(std::size_t i) const {
    const auto rep = static_cast<std::size_t>(m_impl->representative[i]);
    return m_impl->adjacency[rep];
}

void BoundedVoronoi::compute(std::span<const Vec2> sites, const Rect& bounds) {
    Impl& im = *m_impl;
    const std::size_t n = sites.size();
    m_cells.resize(n);
    m_share.assign(n, 1);
    im.representative.resize(n);
    im.adjacency.resize(n);
    for (auto& a : im.adjacency) a.clear();
    if (n == 0) return;

    // 1. Group exact duplicates: CGAL would merge them silently and we would
    //    lose track of which robot owns the cell.
    im.order.resize(n);
    std::iota(im.order.begin(), im.order.end(), 0);
    std::sort(im.order.begin(), im.order.end(), [&](int a, int b) {
        const Vec2& pa = sites[static_cast<std::size_t>(a)];
        const Vec2& pb = sites[static_cast<std::size_t>(b)];
        return lexLess(pa, pb) || (pa == pb && a < b);
    });
    im.uniqueSites.clear();
    for (std::size_t k = 0; k < n; ++k) {
        const int s = im.order[k];
        if (k > 0 && sites[static_cast<std::size_t>(s)] == sites[static_cast<std::size_t>(im.order[k - 1])]) {
            im.representative[static_cast<std::size_t>(s)] = im.representative[static_cast<std::size_t>(im.order[k - 1])];
        } else {
            im.representative[static_cast<std::size_t>(s)] = s;
            im.uniqueSites.push_back(s);
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (static_cast<int>(i) != im.representative[i]) ++m_share[static_cast<std::size_t>(im.representative[i])];
    }
    for (std::size_t i = 0; i < n; ++i) m_share[i] = m_share[static_cast<std::size_t>(im.representative[i])];

    // 2. Delaunay neighbours of each distinct site.
    const std::size_t unique = im.uniqueSites.size();
    if (unique >= 2) {
        im.points.clear();
        for (int s : im.uniqueSites) {
            const Vec2& p = sites[static_cast<std::size_t>(s)];
            im.points.emplace_back(CgalPoint(p.x(), p.y()), s);
        }
        im.triangulation.clear();
        im.triangulation.insert(im.points.begin(), im.points.end());
        if (im.triangulation.dimension() == 2) {
            for (auto v = im.triangulation.finite_vertices_begin(); v != im.triangulation.finite_vertices_end(); ++v) {
                auto& adj = im.adjacency[static_cast<std::size_t>(v->info())];
                auto circ = im.triangulation.incident_vertices(v);
                const auto start = circ;
                do {
                    if (!im.triangulation.is_infinite(circ)) adj.push_back(circ->info());
                } while (++circ != start);
            }
        } else {
            // All sites on one line (the authors' initial pose): a 1-D
            // triangulation. Lexicographic order is the order along the line,
            // and each site's neighbours are the previous and next one.
            for (std::size_t k = 0; k < unique; ++k) {
                auto& adj = im.adjacency[static_cast<std::size_t>(im.uniqueSites[k])];
                if (k > 0) adj.push_back(im.uniqueSites[k - 1]);
                if (k + 1 < unique) adj.push_back(im.uniqueSites[k + 1]);
            }
        }
    }

    // 3. Each cell: the rectangle cut by the bisectors with every neighbour.
    for (int s : im.uniqueSites) {
        const auto si = static_cast<std::size_t>(s);
        Polygon& cell = m_cells[si];
        cell.assign({bounds.min, Vec2(bounds.max.x(), bounds.min.y()), bounds.max,
                     Vec2(bounds.min.x(), bounds.max.y())});
        const Vec2& p = sites[si];
        for (int other : im.adjacency[si]) {
            const Vec2& q = sites[static_cast<std::size_t>(other)];
            const Vec2 d = q - p;
            const double len = d.norm();
            SP_ASSERT(len > 0.0, "distinct sites have distinct positions");
            const Vec2 normal = d / len;
            // Points closer to p than to q: normal.x <= normal.(p+q)/2.
            const double offset = normal.dot(0.5 * (p + q));
            clipHalfPlane(cell, normal, offset, im.scratch);
            if (cell.empty()) break;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        const auto rep = static_cast<std::size_t>(im.representative[i]);
        if (rep != i) m_cells[i] = m_cells[rep];
    }
}

}  // namespace swarmpaint::coverage
