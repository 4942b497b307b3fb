#pragma once
// The isometric drawing of grid boxes shared by the instructions: the
// projection, the faces and stud of one unit cell, the plate under the boxes.
// The viewer looks from +X, +Z and above; a cell can only hide cells with
// smaller i, j or level, so increasing (i + j + level, level) is a valid
// painter's order for unit cells.

#include <string>
#include <vector>

#include "view/instructions.hpp"

namespace fabplan::view::iso {

constexpr double kCell = 40.0;   // LDU per stud cell
constexpr double kLevel = 24.0;  // LDU per level

struct Point {
  double x = 0;
  double y = 0;
};

// Isometric projection of a plate-frame point in LDU (y down).
[[nodiscard]] Point project(double x, double y, double z);
// The projected corner of stud cell (i, j) at the bottom of `level`: a cell's drawing origin.
[[nodiscard]] Point cell_origin(int i, int j, int level);

[[nodiscard]] std::string fmt(double v);

// What a picture covers, in projected LDU.
struct Extent {
  double min_x = 1e18;
  double min_y = 1e18;
  double max_x = -1e18;
  double max_y = -1e18;
  void see(Point q);
  void see(const Extent& e);
  [[nodiscard]] bool overlaps(const Extent& e) const;
  [[nodiscard]] bool empty() const { return min_x > max_x; }
};

// Everything a unit cell of stud cell (i, j) at `level` can paint: its faces, outlines and stud.
[[nodiscard]] Extent cell_extent(int i, int j, int level);

// Which of a unit cell's edges lie on its box's boundary, and which faces show.
struct CellEdges {
  bool top = false;     // the box's top level: a top face and a stud
  bool face_x = false;  // the box's +X side: a +X face
  bool face_z = false;  // the box's +Z side: a +Z face
  bool lo_i = false;
  bool lo_j = false;
  bool lo_l = false;
  [[nodiscard]] int bits() const;
};

[[nodiscard]] CellEdges cell_edges(const GridBox& box, int i, int j, int level);

// The SVG elements of one unit cell drawn with its origin at (0, 0).
[[nodiscard]] std::string cell_drawing(GridBox::Style style, const std::string& rgb, const CellEdges& edges);

// The plate under the boxes' footprint, with a margin of a stud, as an SVG polygon; `extent` sees it.
[[nodiscard]] std::string plate_drawing(const std::vector<GridBox>& boxes, Extent& extent);

}  // namespace fabplan::view::iso
