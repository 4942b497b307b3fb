#include "fabplan/studgrid/catalogue_measure.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <map>
#include <set>
#include <sstream>
#include <utility>

namespace fabplan::studgrid {
namespace {

constexpr double kTolerance = 1e-3;  // LDU; library coordinates are written to a few decimals
constexpr int kMaxAliasChain = 16;

bool near(double a, double b) { return std::abs(a - b) < kTolerance; }
bool whole_multiple(double v, double unit) { return near(v / unit, std::round(v / unit)); }

std::string format_number(double v) {
  if (near(v, std::round(v))) return std::to_string(std::lround(v));
  std::ostringstream out;
  out << std::round(v * 1000.0) / 1000.0;
  return out.str();
}

// "~Moved to 8\\stud8" -> "8/stud8.dat"; empty when the title is no move. The library also
// writes "~Moved To" (3023, Plate 1 x 2).
std::string moved_target(std::string_view title) {
  constexpr std::string_view kMoved = "~moved to ";
  const std::string_view head = title.substr(0, kMoved.size());
  if (!std::equal(head.begin(), head.end(), kMoved.begin(), kMoved.end(),
                  [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; })) {
    return {};
  }
  std::string target = ldraw::normalise_reference(title.substr(kMoved.size()));
  if (target.size() < 4 || target.substr(target.size() - 4) != ".dat") target += ".dat";
  return target;
}

bool is_alias(const ldraw::PartHeader& header) {
  return header.ldraw_org.find("Alias") != std::string::npos || (!header.title.empty() && header.title.front() == '=');
}

// The top studs: stud primitives whose up points up (-Y).
std::vector<ldraw::Vec3> top_studs_of(const ldraw::PartMeasurement& part, int& anti_studs, int& other_studs) {
  std::vector<ldraw::Vec3> out;
  for (const ldraw::StudPlacement& s : part.studs) {
    if (s.role == ldraw::StudRole::kAntiStud) {
      ++anti_studs;
    } else if (near(s.axis.y, -1.0)) {
      out.push_back(s.position);
    } else {
      ++other_studs;
    }
  }
  return out;
}

// Why the part's box and top are not those of a straight stud-grid part, or empty when they are.
std::string check_grid(const CatalogueRow& row, int other_studs, const StudGridFamily& family) {
  const ldraw::Box& b = row.bbox;
  if (b.empty()) return "it has no geometry";
  if (row.top_studs.empty()) return "it has no studs on top";
  if (other_studs > 0) return "it has studs that do not point up";
  const double top = row.top_studs.front().y;
  for (const ldraw::Vec3& s : row.top_studs) {
    if (!near(s.y, top)) return "its top studs are not all at one height";
  }
  if (!near(top, 0.0)) return "its top face is not at its origin";
  const double width = b.max.x - b.min.x;
  const double depth = b.max.z - b.min.z;
  if (!whole_multiple(width, family.pitch_ldu) || !whole_multiple(depth, family.pitch_ldu)) {
    return "its footprint is not a whole number of " + format_number(family.pitch_ldu) + " LDU cells";
  }
  if (!near(b.min.x, -b.max.x) || !near(b.min.z, -b.max.z)) return "its footprint is not centred on its origin";
  if (!near(b.min.y, top - family.stud_height_ldu))
    return "something rises above its studs, or its studs are not full height";
  return {};
}

// Empty when the top studs sit one on every cell centre (a base plate may lack its four corners).
std::string check_studs_fill(const CatalogueRow& row, double pitch, bool& studless_corners) {
  const long nx = std::lround((row.bbox.max.x - row.bbox.min.x) / pitch);
  const long nz = std::lround((row.bbox.max.z - row.bbox.min.z) / pitch);
  std::set<std::pair<long, long>> cells;
  for (const ldraw::Vec3& s : row.top_studs) {
    const double cx = (s.x - row.bbox.min.x - pitch / 2) / pitch;
    const double cz = (s.z - row.bbox.min.z - pitch / 2) / pitch;
    if (!whole_multiple(cx, 1.0) || !whole_multiple(cz, 1.0)) return "its top studs are not on cell centres";
    if (!cells.emplace(std::lround(cx), std::lround(cz)).second) return "it has two studs on one cell";
  }
  const std::set<std::pair<long, long>> corners{{0, 0}, {0, nz - 1}, {nx - 1, 0}, {nx - 1, nz - 1}};
  studless_corners = false;
  if (static_cast<long>(cells.size()) == nx * nz) return {};
  const bool corners_free = std::none_of(corners.begin(), corners.end(), [&](const auto& c) { return cells.count(c); });
  if (corners_free && static_cast<long>(cells.size()) == nx * nz - 4) {
    studless_corners = true;
    return {};
  }
  return "its top studs do not fill every cell (" + std::to_string(cells.size()) + " of " + std::to_string(nx * nz) +
         ")";
}

// Empty when the body is a base plate or a whole number of levels; sets the kind: a plate is one
// plate high, anything higher a brick.
std::string check_height(CatalogueRow& row, bool studless_corners, const StudGridFamily& family) {
  const double height = row.bbox.max.y;
  const double level = family.level_ldu;
  if (near(height, family.baseplate_ldu)) {
    row.kind = RowKind::kBaseplate;
    return {};
  }
  if (studless_corners) return "it lacks its corner studs but is not a base plate";
  if (!whole_multiple(height, level) || height < level - kTolerance) {
    std::ostringstream reason;
    reason << "its body is " << height << " LDU high, not a whole number of " << format_number(level) << " LDU levels";
    return reason.str();
  }
  row.kind = near(height, family.plate_ldu) ? RowKind::kPlate : RowKind::kBrick;
  return {};
}

// The interval [lo, hi] along `along` that edges on one side of the bottom outline cover, merged.
struct SideLine {
  bool along_z;  // the side runs along Z (at x = at), else along X (at z = at)
  double at;
  double from;
  double to;
};

bool side_covered(const std::vector<ldraw::Segment>& edges, double bottom, const SideLine& side) {
  std::vector<std::pair<double, double>> spans;
  for (const ldraw::Segment& e : edges) {
    if (!near(e.a.y, bottom) || !near(e.b.y, bottom)) continue;
    const double across_a = side.along_z ? e.a.x : e.a.z;
    const double across_b = side.along_z ? e.b.x : e.b.z;
    if (!near(across_a, side.at) || !near(across_b, side.at)) continue;
    const double a = side.along_z ? e.a.z : e.a.x;
    const double b = side.along_z ? e.b.z : e.b.x;
    spans.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(spans.begin(), spans.end());
  double reached = side.from;
  for (const auto& [lo, hi] : spans) {
    if (lo > reached + kTolerance) return false;
    reached = std::max(reached, hi);
  }
  return reached >= side.to - kTolerance;
}

// A straight part stands on its whole outline: edges at its lowest face run all round the footprint
// (an arch, a cut-out, legs or a round body leave gaps).
bool stands_on_whole_outline(const ldraw::PartMeasurement& part) {
  const ldraw::Box& b = part.bbox;
  const SideLine sides[] = {{true, b.min.x, b.min.z, b.max.z},
                            {true, b.max.x, b.min.z, b.max.z},
                            {false, b.min.z, b.min.x, b.max.x},
                            {false, b.max.z, b.min.x, b.max.x}};
  return std::all_of(std::begin(sides), std::end(sides),
                     [&](const SideLine& s) { return side_covered(part.edges, b.max.y, s); });
}

// An underside that takes studs is open: edges at its lowest face lie inside the outline too (the
// walls' inner side, the tubes). A closed bottom (an inverted tile) has only its outline there.
bool has_open_underside(const ldraw::PartMeasurement& part) {
  const ldraw::Box& b = part.bbox;
  auto inside = [&](const ldraw::Vec3& p) {
    return near(p.y, b.max.y) && p.x > b.min.x + kTolerance && p.x < b.max.x - kTolerance &&
           p.z > b.min.z + kTolerance && p.z < b.max.z - kTolerance;
  };
  return std::any_of(part.edges.begin(), part.edges.end(),
                     [&](const ldraw::Segment& e) { return inside(e.a) && inside(e.b); });
}

void measure_geometry(const ldraw::PartMeasurement& part, const StudGridFamily& family, CatalogueRow& row) {
  int other_studs = 0;
  row.bbox = part.bbox;
  row.top_studs = top_studs_of(part, row.anti_studs, other_studs);
  std::string reason = check_grid(row, other_studs, family);
  bool studless_corners = false;
  if (reason.empty()) reason = check_studs_fill(row, family.pitch_ldu, studless_corners);
  if (reason.empty()) reason = check_height(row, studless_corners, family);
  // A base plate lies on the table and nothing stands on its rounded corners: only what stands on
  // studs must stand on its whole outline.
  if (reason.empty() && row.kind != RowKind::kBaseplate && !stands_on_whole_outline(part)) {
    reason = "its underside does not reach the whole outline";
  }
  if (reason.empty() && row.kind != RowKind::kBaseplate && !has_open_underside(part)) {
    reason = "its underside is closed: it takes no studs";
  }
  if (reason.empty() && row.title.front() == '~') reason = "LDraw marks it (~) as a piece of another part";
  if (!reason.empty()) {
    row.kind = RowKind::kNotBuildable;
    row.reason = std::move(reason);
  }
}

bool buildable(RowKind kind) {
  return kind == RowKind::kBrick || kind == RowKind::kPlate || kind == RowKind::kBaseplate;
}

// Follows aliases and moves to a buildable row; rows that lead nowhere buildable are not buildable.
void resolve_targets(std::vector<CatalogueRow>& rows) {
  std::map<std::string, const CatalogueRow*> by_file;
  for (const CatalogueRow& row : rows) by_file.emplace(row.file, &row);
  std::vector<std::pair<std::string, std::string>> resolved;  // (target, reason) per row
  for (const CatalogueRow& row : rows) {
    std::string target = row.target;
    const CatalogueRow* at = &row;
    for (int step = 0; at != nullptr && at->kind == RowKind::kAlias && step < kMaxAliasChain; ++step) {
      target = at->target;
      auto it = by_file.find(target);
      at = it == by_file.end() ? nullptr : it->second;
    }
    if (row.kind != RowKind::kAlias) {
      resolved.emplace_back(row.target, row.reason);
    } else if (at != nullptr && buildable(at->kind)) {
      resolved.emplace_back(at->file, std::string());
    } else {
      resolved.emplace_back(std::string(), "it stands for " + target + ", which is not buildable");
    }
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].kind != RowKind::kAlias) continue;
    rows[i].target = resolved[i].first;
    rows[i].reason = resolved[i].second;
    if (rows[i].target.empty()) rows[i].kind = RowKind::kNotBuildable;
  }
}

// The table's order: buildable rows by kind (bricks, plates, base plates), larger footprints
// first, so that a list of them (the base plates a model may stand on) starts with the usual ones;
// then aliases, then the known parts, each by file.
void sort_rows(std::vector<CatalogueRow>& rows) {
  auto area = [](const CatalogueRow& r) {
    return r.bbox.empty() || !buildable(r.kind) ? 0.0 : (r.bbox.max.x - r.bbox.min.x) * (r.bbox.max.z - r.bbox.min.z);
  };
  std::sort(rows.begin(), rows.end(), [&](const CatalogueRow& a, const CatalogueRow& b) {
    if (a.kind != b.kind) return static_cast<int>(a.kind) < static_cast<int>(b.kind);
    if (!near(area(a), area(b))) return area(a) > area(b);
    return a.file < b.file;
  });
}

std::string format_list(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end(), near), values.end());
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + format_number(values[i]);
  return out + "]";
}

std::string format_range(double lo, double hi) { return "[" + format_number(lo) + "," + format_number(hi) + "]"; }

std::string clean_cell(std::string text) {
  std::replace(text.begin(), text.end(), '\t', ' ');
  return text;
}

void write_row(std::ostream& out, const CatalogueRow& row) {
  out << row.file << '\t' << clean_cell(row.title) << '\t' << clean_cell(row.category) << '\t';
  if (row.bbox.empty()) {
    out << "-\t-\t-\t0\t-\t-\t-\t" << row.anti_studs;
  } else {
    std::vector<double> xs, ys, zs;
    for (const ldraw::Vec3& s : row.top_studs) {
      xs.push_back(s.x);
      ys.push_back(s.y);
      zs.push_back(s.z);
    }
    out << format_range(row.bbox.min.x, row.bbox.max.x) << '\t' << format_range(row.bbox.min.y, row.bbox.max.y) << '\t'
        << format_range(row.bbox.min.z, row.bbox.max.z) << '\t' << row.top_studs.size() << '\t' << format_list(ys)
        << '\t' << format_list(xs) << '\t' << format_list(zs) << '\t' << row.anti_studs;
  }
  out << '\t' << to_string(row.kind) << '\t' << (row.target.empty() ? "-" : row.target) << '\t'
      << (row.reason.empty() ? "-" : clean_cell(row.reason)) << '\n';
}

}  // namespace

const char* to_string(RowKind kind) {
  switch (kind) {
    case RowKind::kBrick:
      return "brick";
    case RowKind::kPlate:
      return "plate";
    case RowKind::kBaseplate:
      return "baseplate";
    case RowKind::kAlias:
      return "alias";
    case RowKind::kNotBuildable:
      return "not-buildable";
  }
  return "not-buildable";
}

CatalogueRow classify_part(const ldraw::PartMeasurement& part, const StudGridFamily& family) {
  CatalogueRow row;
  row.file = part.name;
  row.title = part.header.title;
  row.category = part.header.category;
  if (is_alias(part.header)) {
    row.bbox = part.bbox;
    int other_studs = 0;
    row.top_studs = top_studs_of(part, row.anti_studs, other_studs);
    row.kind = part.subfiles.size() == 1 ? RowKind::kAlias : RowKind::kNotBuildable;
    if (row.kind == RowKind::kAlias) row.target = part.subfiles.front();
    if (row.kind != RowKind::kAlias) row.reason = "it is an alias of no single part";
    return row;
  }
  measure_geometry(part, family, row);
  return row;
}

int MeasuredCatalogue::count(RowKind kind) const {
  return static_cast<int>(
      std::count_if(rows.begin(), rows.end(), [&](const CatalogueRow& r) { return r.kind == kind; }));
}

MeasuredCatalogue measure_catalogue(const ldraw::PartLibrary& library, const StudGridFamily& family) {
  ldraw::PartMeasurer measurer(library, family.primitives);
  MeasuredCatalogue out;
  std::map<std::string, ldraw::PartSummary> summaries;
  for (const std::string& name : library.part_names()) {
    if (name.size() < 4 || name.substr(name.size() - 4) != ".dat") continue;
    ldraw::PartSummary summary = measurer.summary(name);
    out.newest_update = std::max(out.newest_update, summary.update);
    summaries.emplace(name, std::move(summary));
    ++out.parts_read;
  }
  // A move leads to one of the family's parts when its chain of moves ends at one.
  auto leads_to_family = [&](std::string name) {
    for (int step = 0; step < kMaxAliasChain; ++step) {
      auto it = summaries.find(name);
      if (it == summaries.end()) return false;
      const ldraw::PartSummary& s = it->second;
      if (moved_target(s.title).empty()) return family.selects(s.title, s.category);
      name = moved_target(s.title);
    }
    return false;
  };
  const std::set<std::string> foreign(family.foreign.files.begin(), family.foreign.files.end());
  for (const auto& [name, summary] : summaries) {
    const std::string& title = summary.title;
    const std::string moved = moved_target(title);
    if (!moved.empty()) {
      if (leads_to_family(moved)) out.rows.push_back({name, title, "Moved", RowKind::kAlias, moved, {}, {}, {}, 0});
      continue;
    }
    if (!family.selects(title, summary.category) && foreign.count(name) == 0) continue;
    out.rows.push_back(classify_part(measurer.measure(name), family));
    if (foreign.count(name)) {
      out.rows.back().kind = RowKind::kNotBuildable;
      out.rows.back().reason = family.foreign.reason;
    }
  }
  resolve_targets(out.rows);
  sort_rows(out.rows);
  return out;
}

std::string catalogue_tsv(const MeasuredCatalogue& catalogue, const std::vector<std::string>& comment) {
  std::ostringstream out;
  for (const std::string& line : comment) out << "# " << line << '\n';
  out << "file\ttitle\tcategory\tbbox_x\tbbox_y\tbbox_z\tn_top_studs\ttop_stud_y\ttop_stud_x\ttop_stud_z\tn_tubes\tkind"
         "\ttarget\treason\n";
  for (const CatalogueRow& row : catalogue.rows) write_row(out, row);
  return out.str();
}

}  // namespace fabplan::studgrid
