#pragma once
// Uneven ground as a regular height grid: bilinear heights between the nodes, exact line of
// sight by walking every cell the ray crosses, and Z_max / alpha_0 of conditions (21) / (22).
#include "terrain.hpp"

#include <cstddef>
#include <vector>

namespace uavcov {

// The largest grid the terrain topic carries: 2,000,000 float heights are 8 MB, the largest
// message the shared-memory transport is configured for (idl/participant.cpp).
inline constexpr std::size_t kMaxGridNodes = 2'000'000;

// Heights h(i, j) at the nodes (origin.x + i cell, origin.y + j cell), i along x (columns), j
// along y (rows), stored row-major from the south row. Between nodes the surface is the bilinear
// patch of the cell's four corners; outside the node rectangle the edge heights extend outwards
// (clamped), so that a UAV turning just outside the region still gets a defined ground.
// Heights are floats because that is what the terrain topic carries: a receiver rebuilds exactly
// the surface the world simulates with.
class GridTerrain final : public Terrain {
 public:
  // @pre columns >= 2, rows >= 2, heights.size() == columns * rows <= kMaxGridNodes, cell > 0,
  //      origin, cell and heights finite.
  // @throws std::invalid_argument naming the first violated condition.
  GridTerrain(int columns, int rows, const Vec2& origin, double cell, std::vector<float> heights);

  double height(const Vec2& xy) const override;
  bool line_of_sight(const Vec3& from, const Vec3& to) const override;
  double max_height() const override { return max_height_; }
  double max_slope_angle() const override { return max_slope_angle_; }

  int columns() const { return columns_; }
  int rows() const { return rows_; }
  const Vec2& origin() const { return origin_; }  // position of node (0, 0), m
  double cell() const { return cell_; }           // node spacing, m
  const std::vector<float>& heights() const { return heights_; }
  float at(int i, int j) const {
    return heights_[static_cast<std::size_t>(j) * static_cast<std::size_t>(columns_) +
                    static_cast<std::size_t>(i)];
  }

 private:
  int columns_;
  int rows_;
  Vec2 origin_;
  double cell_;
  std::vector<float> heights_;
  double max_height_ = 0.0;
  double max_slope_angle_ = 0.0;
};

}  // namespace uavcov
