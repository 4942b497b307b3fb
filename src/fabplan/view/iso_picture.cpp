#include "fabplan/view/iso_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "fabplan/view/view_model.hpp"

namespace fabplan::view::iso {
namespace {

const double kCos30 = std::sqrt(3.0) / 2.0;

std::string shade(const std::string& rgb, double factor) {
  unsigned r = 128;
  unsigned g = 128;
  unsigned b = 128;
  if (rgb.size() == 7) std::sscanf(rgb.c_str() + 1, "%02x%02x%02x", &r, &g, &b);
  auto f = [&](unsigned v) { return static_cast<unsigned>(std::lround(std::min(255.0, v * factor))); };
  char out[8];
  std::snprintf(out, sizeof out, "#%02X%02X%02X", f(r), f(g), f(b));
  return out;
}

std::string polygon(const std::vector<Point>& pts) {
  std::string s;
  for (const Point& p : pts) s += fmt(p.x) + "," + fmt(p.y) + " ";
  if (!s.empty()) s.pop_back();
  return s;
}

// How a box's faces are drawn: its class, outline colour and width, ghosts translucent.
struct FaceStyle {
  bool ghost = false;
  std::string cls;
  std::string line;
  std::string width;
  std::string opacity;
};

FaceStyle face_style(const PictureGrid& grid, GridBox::Style style) {
  FaceStyle f;
  f.ghost = style == GridBox::Style::kGhost;
  f.cls = f.ghost ? "ghost" : style == GridBox::Style::kNew ? "new" : "built";
  f.line = style == GridBox::Style::kNew ? "#E0007A" : f.ghost ? "#9AA1AB" : "#1D2430";
  f.width = scaled(grid, style == GridBox::Style::kNew ? 3 : 1);
  f.opacity = f.ghost ? " fill-opacity=\"0.12\"" : "";
  return f;
}

// The elements of one unit cell at stud cell (i, j) and `level`, in absolute coordinates.
class CellPainter {
 public:
  CellPainter(std::ostream& out, const PictureGrid& grid, GridBox::Style style, std::string rgb)
      : out_(out),
        grid_(grid),
        style_(face_style(grid, style)),
        rgb_(std::move(rgb)),
        hairline_(scaled(grid, 0.6)),
        dashes_(scaled(grid, 3)) {}

  // The visible faces (+X, +Z, top) and the stud on a top face.
  void cell(int i, int j, int level, const CellEdges& e) {
    const double x0 = i * grid_.pitch;
    const double x1 = x0 + grid_.pitch;
    const double z0 = j * grid_.pitch;
    const double z1 = z0 + grid_.pitch;
    const double ytop = -(level + 1) * grid_.level;
    const double ybot = -level * grid_.level;
    if (e.face_x) {
      face({project(x1, ybot, z0), project(x1, ytop, z0), project(x1, ytop, z1), project(x1, ybot, z1)},
           shade(rgb_, 0.78), {e.lo_j, e.top, e.face_z, e.lo_l});
    }
    if (e.face_z) {
      face({project(x0, ybot, z1), project(x1, ybot, z1), project(x1, ytop, z1), project(x0, ytop, z1)},
           shade(rgb_, 0.62), {e.lo_l, e.face_x, e.top, e.lo_i});
    }
    if (!e.top) return;
    face({project(x0, ytop, z0), project(x1, ytop, z0), project(x1, ytop, z1), project(x0, ytop, z1)}, rgb_,
         {e.lo_j, e.face_x, e.face_z, e.lo_i});
    if (!style_.ghost) stud(x0, ytop, z0);
  }

 private:
  // A face: filled without seams, its outline only along the box's boundary.
  void face(const std::vector<Point>& pts, const std::string& fill, const std::vector<bool>& edges) {
    // Built faces get a hairline of their own colour against seams; translucent ghosts get none.
    out_ << "<polygon class=\"" << style_.cls << "\" points=\"" << polygon(pts) << "\" fill=\"" << fill << "\""
         << (style_.ghost ? std::string(" stroke=\"none\"")
                          : " stroke=\"" + fill + "\" stroke-width=\"" + hairline_ + "\"")
         << style_.opacity << "/>\n";
    for (std::size_t e = 0; e < pts.size(); ++e) {
      if (!edges[e]) continue;
      const Point& a = pts[e];
      const Point& b = pts[(e + 1) % pts.size()];
      out_ << "<line x1=\"" << fmt(a.x) << "\" y1=\"" << fmt(a.y) << "\" x2=\"" << fmt(b.x) << "\" y2=\"" << fmt(b.y)
           << "\" stroke=\"" << style_.line << "\" stroke-width=\"" << style_.width << "\" stroke-linecap=\"round\""
           << (style_.ghost ? " stroke-opacity=\"0.6\" stroke-dasharray=\"" + dashes_ + " " + dashes_ + "\"" : "")
           << "/>\n";
    }
  }

  // A stud on the top face of the cell at (x0, z0), in the middle, of the grid's size: its side
  // (darker), then its top, as ellipses of the projected circle.
  void stud(double x0, double ytop, double z0) {
    const double middle = grid_.pitch / 2;
    const Point base = project(x0 + middle, ytop, z0 + middle);
    const Point lid = project(x0 + middle, ytop - grid_.stud_height, z0 + middle);
    const double rx = grid_.stud_radius * std::sqrt(2.0) * kCos30;
    const double ry = grid_.stud_radius * std::sqrt(2.0) * 0.5;
    out_ << "<path class=\"stud\" d=\"M" << fmt(base.x - rx) << "," << fmt(base.y) << " A" << fmt(rx) << "," << fmt(ry)
         << " 0 0 0 " << fmt(base.x + rx) << "," << fmt(base.y) << " L" << fmt(lid.x + rx) << "," << fmt(lid.y) << " L"
         << fmt(lid.x - rx) << "," << fmt(lid.y) << " Z\" fill=\"" << shade(rgb_, 0.8) << "\"/>\n";
    out_ << "<ellipse cx=\"" << fmt(lid.x) << "\" cy=\"" << fmt(lid.y) << "\" rx=\"" << fmt(rx) << "\" ry=\"" << fmt(ry)
         << "\" fill=\"" << shade(rgb_, 1.08) << "\" stroke=\"" << shade(rgb_, 0.7) << "\" stroke-width=\"" << hairline_
         << "\"/>\n";
  }

  std::ostream& out_;
  const PictureGrid& grid_;
  FaceStyle style_;
  std::string rgb_;
  std::string hairline_;  // the width of seams and stud outlines
  std::string dashes_;    // of a ghost's outline
};

// One unit cell (a stud cell at one level) of a box.
struct Cell {
  int i, j, level;
  std::size_t box;
};

// Unit cells of every box, far to near (see the header).
std::vector<Cell> painter_cells(const std::vector<GridBox>& boxes) {
  std::vector<Cell> cells;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const GridBox& g = boxes[b];
    for (int di = 0; di < g.size_i; ++di) {
      for (int dj = 0; dj < g.size_j; ++dj) {
        for (int dl = 0; dl < g.height; ++dl) cells.push_back({g.i + di, g.j + dj, g.level + dl, b});
      }
    }
  }
  std::stable_sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) {
    const int ka = a.i + a.j + a.level;
    const int kb = b.i + b.j + b.level;
    if (ka != kb) return ka < kb;
    return a.level < b.level;
  });
  return cells;
}

std::vector<Point> plate_outline(const PictureGrid& grid, const std::vector<GridBox>& boxes) {
  int i0 = 0;
  int j0 = 0;
  int i1 = 1;
  int j1 = 1;
  if (!boxes.empty()) {
    i0 = j0 = 1 << 30;
    i1 = j1 = -(1 << 30);
    for (const GridBox& g : boxes) {
      i0 = std::min(i0, g.i);
      j0 = std::min(j0, g.j);
      i1 = std::max(i1, g.i + g.size_i);
      j1 = std::max(j1, g.j + g.size_j);
    }
  }
  --i0;
  --j0;
  ++i1;
  ++j1;
  const double c = grid.pitch;
  return {project(i0 * c, 0, j0 * c), project(i1 * c, 0, j0 * c), project(i1 * c, 0, j1 * c),
          project(i0 * c, 0, j1 * c)};
}

// The SVG element around a picture's body: white background, caption above.
std::string svg_document(const PictureGrid& grid, const std::string& body, const Extent& e,
                         const std::string& caption) {
  const double margin = 16 * grid.scale();
  const double caption_h = caption.empty() ? 0 : 28 * grid.scale();
  const double w = e.max_x - e.min_x + 2 * margin;
  const double h = e.max_y - e.min_y + 2 * margin + caption_h;
  const double x = e.min_x - margin;
  const double y = e.min_y - margin - caption_h;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" << fmt(x) << " " << fmt(y) << " " << fmt(w) << " "
      << fmt(h) << "\" width=\"" << fmt(w) << "\" height=\"" << fmt(h) << "\">\n";
  svg << "<rect x=\"" << fmt(x) << "\" y=\"" << fmt(y) << "\" width=\"" << fmt(w) << "\" height=\"" << fmt(h)
      << "\" fill=\"#FFFFFF\"/>\n";
  if (!caption.empty()) {
    svg << "<text x=\"" << fmt(e.min_x) << "\" y=\"" << fmt(e.min_y - margin)
        << "\" font-family=\"sans-serif\" font-size=\"" << scaled(grid, 18) << "\""
        << " fill=\"#1D2430\">" << html_escape(caption) << "</text>\n";
  }
  svg << body << "</svg>\n";
  return svg.str();
}

}  // namespace

Point project(double x, double y, double z) { return {(x - z) * kCos30, (x + z) * 0.5 + y}; }

Point cell_origin(const PictureGrid& grid, int i, int j, int level) {
  return project(i * grid.pitch, -level * grid.level, j * grid.pitch);
}

std::string fmt(double v) {
  char out[32];
  std::snprintf(out, sizeof out, "%.1f", v);
  return out;
}

std::string scaled(const PictureGrid& grid, double duplo_width) {
  char out[32];
  std::snprintf(out, sizeof out, "%g", duplo_width * grid.scale());
  return out;
}

void Extent::see(Point q) {
  min_x = std::min(min_x, q.x);
  max_x = std::max(max_x, q.x);
  min_y = std::min(min_y, q.y);
  max_y = std::max(max_y, q.y);
}

void Extent::see(const Extent& e) {
  if (e.empty()) return;
  see(Point{e.min_x, e.min_y});
  see(Point{e.max_x, e.max_y});
}

bool Extent::overlaps(const Extent& e) const {
  return min_x <= e.max_x && e.min_x <= max_x && min_y <= e.max_y && e.min_y <= max_y;
}

Extent cell_extent(const PictureGrid& grid, int i, int j, int level) {
  // The hexagon of the cell's box; the stud stays inside it (it stands lower than half a pitch);
  // outlines reach at most 1.5 beyond.
  const double pad = cell_pad(grid);
  const double c = grid.pitch;
  const double x0 = i * c;
  const double z0 = j * c;
  Extent e;
  e.see(project(x0 + c, -level * grid.level, z0));
  e.see(project(x0, -level * grid.level, z0 + c));
  e.see(project(x0 + c, -level * grid.level, z0 + c));
  e.see(project(x0, -(level + 1) * grid.level, z0));
  e.min_x -= pad;
  e.min_y -= pad;
  e.max_x += pad;
  e.max_y += pad;
  return e;
}

int CellEdges::bits() const {
  return (top ? 1 : 0) | (face_x ? 2 : 0) | (face_z ? 4 : 0) | (lo_i ? 8 : 0) | (lo_j ? 16 : 0) | (lo_l ? 32 : 0);
}

CellEdges cell_edges(const GridBox& g, int i, int j, int level) {
  CellEdges e;
  e.top = level == g.level + g.height - 1;
  e.face_x = i == g.i + g.size_i - 1;
  e.face_z = j == g.j + g.size_j - 1;
  e.lo_i = i == g.i;
  e.lo_j = j == g.j;
  e.lo_l = level == g.level;
  return e;
}

std::string cell_drawing(const PictureGrid& grid, GridBox::Style style, const std::string& rgb,
                         const CellEdges& edges) {
  std::ostringstream out;
  CellPainter(out, grid, style, rgb).cell(0, 0, 0, edges);
  return out.str();
}

std::string plate_drawing(const PictureGrid& grid, const std::vector<GridBox>& boxes, Extent& extent) {
  const std::vector<Point> outline = plate_outline(grid, boxes);
  for (const Point& q : outline) extent.see(q);
  return "<polygon class=\"plate\" points=\"" + polygon(outline) +
         "\" fill=\"#D9DDE3\" stroke=\"#AEB4BD\" stroke-width=\"" + scaled(grid, 1) + "\"/>\n";
}

}  // namespace fabplan::view::iso

namespace fabplan::view {

std::string render_svg(const std::vector<GridBox>& boxes, const PictureGrid& grid, const std::string& caption) {
  iso::Extent extent;
  std::ostringstream body;
  body << iso::plate_drawing(grid, boxes, extent);
  for (const iso::Cell& c : iso::painter_cells(boxes)) {
    const GridBox& g = boxes[c.box];
    iso::CellPainter(body, grid, g.style, g.rgb).cell(c.i, c.j, c.level, iso::cell_edges(g, c.i, c.j, c.level));
    extent.see(iso::cell_extent(grid, c.i, c.j, c.level));
  }
  return iso::svg_document(grid, body.str(), extent, caption);
}

}  // namespace fabplan::view
