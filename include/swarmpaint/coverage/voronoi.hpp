#pragma once
// The Voronoi partition of a rectangle among a set of sites, each cell
// clipped to the rectangle.
//
// Neighbours come from a CGAL Delaunay triangulation; each cell is then the
// rectangle cut by the bisector half-planes of its Delaunay neighbours, which
// is exactly the bounded Voronoi cell. Guards for the cases CGAL handles in its
// own way:
// - duplicate sites (CGAL merges them): all sites at one position share that
//   position's cell; `shareOf(i)` says how many share it, so the caller can
//   split the cell's mass between them;
// - collinear sites (a 1-D triangulation): neighbours are the previous and
//   next site along the line, giving parallel strips;
// - co-circular sites: any triangulation gives the same cells;
// - a site on the border or outside the rectangle: its cell is the part of
//   its true Voronoi cell inside the rectangle, possibly empty;
// - one site: the whole rectangle; no sites: nothing.

#include "swarmpaint/coverage/polygon.hpp"
#include "swarmpaint/core/types.hpp"

#include <memory>
#include <span>
#include <vector>

namespace swarmpaint::coverage {

class BoundedVoronoi {
public:
    BoundedVoronoi();
    ~BoundedVoronoi();
    BoundedVoronoi(BoundedVoronoi&&) noexcept;
    BoundedVoronoi& operator=(BoundedVoronoi&&) noexcept;

    // Computes the cells of `sites` (metres) within `bounds`. Cells stay valid
    // until the next call. Reuses its buffers, so steady-state calls with the
    // same number of sites do not allocate beyond CGAL's own triangulation.
    void compute(std::span<const Vec2> sites, const Rect& bounds);

    std::size_t size() const { return m_cells.size(); }
    // The cell of site i (counter-clockwise, possibly empty).
    const Polygon& cell(std::size_t i) const { return m_cells[i]; }
    // How many sites sit at site i's position (1 unless duplicated).
    int shareOf(std::size_t i) const { return m_share[i]; }
    // Delaunay neighbours of site i (indices into the sites), for tests and overlays.
    std::span<const int> neighbours(std::size_t i) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
    std::vector<Polygon> m_cells;
    std::vector<int> m_share;
};

}  // namespace swarmpaint::coverage
