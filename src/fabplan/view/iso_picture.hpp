#pragma once
// The isometric drawing of grid boxes shared by the instructions: the
// projection, the faces and stud of one unit cell, the plate under the boxes,
// all on a PictureGrid (a stud cell and a level of the model's family, in LDU).
// The viewer looks from +X, +Z and above; a cell can only hide cells with
// smaller i, j or level, so increasing (i + j + level, level) is a valid
// painter's order for unit cells of any proportions.

#include <string>
#include <vector>

#include "fabplan/view/instructions.hpp"

namespace fabplan::view::iso {

struct Point {
  double x = 0;
  double y = 0;
};

// Isometric projection of a plate-frame point in LDU (y down).
[[nodiscard]] Point project(double x, double y, double z);
// The projected corner of stud cell (i, j) at the bottom of `level`: a cell's drawing origin.
[[nodiscard]] Point cell_origin(const PictureGrid& grid, int i, int j, int level);

// A coordinate as the pictures write it (one decimal).
[[nodiscard]] std::string fmt(double v);
// A width or length of decoration (outline, dash, margin) given on DUPLO's grid, at the grid's
// scale, in the fewest digits: 3 -> "3" on DUPLO, "1.5" on System.
[[nodiscard]] std::string scaled(const PictureGrid& grid, double duplo_width);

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

// How far a cell's extent reaches beyond its box's projection: outlines are at most 3 wide at
// the grid's scale.
[[nodiscard]] inline double cell_pad(const PictureGrid& grid) { return 2.0 * grid.scale(); }

// Everything a unit cell of stud cell (i, j) at `level` can paint: its faces, outlines and stud.
[[nodiscard]] Extent cell_extent(const PictureGrid& grid, int i, int j, int level);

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
[[nodiscard]] std::string cell_drawing(const PictureGrid& grid, GridBox::Style style, const std::string& rgb,
                                       const CellEdges& edges);

// The plate under the boxes' footprint, with a margin of a stud, as an SVG polygon; `extent` sees it.
[[nodiscard]] std::string plate_drawing(const PictureGrid& grid, const std::vector<GridBox>& boxes, Extent& extent);

}  // namespace fabplan::view::iso
