#include "fabplan/studgrid/catalogue.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <optional>
#include <sstream>
#include <utility>

#include "fabplan/core/input_error.hpp"
#include "fabplan/studgrid/embedded_data.hpp"

namespace fabplan::studgrid {
namespace {

constexpr double kTolerance = 1e-6;   // for values read from the table
constexpr std::size_t kColumns = 11;  // the columns every table has (the 11-column format)

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t pos = s.find(sep, start);
    if (pos == std::string_view::npos) {
      out.push_back(s.substr(start));
      return out;
    }
    out.push_back(s.substr(start, pos - start));
    start = pos + 1;
  }
}

bool is_multiple_of(double v, double pitch) { return std::abs(v / pitch - std::round(v / pitch)) < kTolerance; }

// Parses rows of one table; throws InputError on a malformed cell.
class RowParser {
 public:
  RowParser(const std::string& source, int line) : source_(source), line_(line) {}

  double number(std::string_view text, const char* column) const {
    text = trim(text);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size()) {
      fail(std::string(column) + " has '" + std::string(text) + "', which is not a number");
    }
    return value;
  }

  // "[-40,40]" -> {-40, 40}
  std::array<double, 2> range(std::string_view text, const char* column) const {
    const std::vector<double> values = list(text, column);
    if (values.size() != 2 || values[0] > values[1]) {
      fail(std::string(column) + " must be [min,max], got '" + std::string(trim(text)) + "'");
    }
    return {values[0], values[1]};
  }

  // "[-60.0, -20.0, 20.0]" or "-460..460 step 40 (24 cols)" -> the stud coordinates.
  std::vector<double> studs(std::string_view text, const char* column) const {
    text = trim(text);
    if (!text.empty() && text.front() == '[') return list(text, column);
    const std::size_t dots = text.find("..");
    const std::size_t step = text.find(" step ");
    if (dots == std::string_view::npos || step == std::string_view::npos || step < dots) {
      fail(std::string(column) + " must be a list [a, b, ...] or 'A..B step S', got '" + std::string(text) + "'");
    }
    const double from = number(text.substr(0, dots), column);
    const double to = number(text.substr(dots + 2, step - dots - 2), column);
    std::string_view rest = trim(text.substr(step + 6));
    const std::size_t space = rest.find(' ');
    const double by = number(rest.substr(0, space), column);
    if (by <= 0.0 || to < from) fail(std::string(column) + " has an empty or backward range");
    std::vector<double> out;
    for (double v = from; v <= to + kTolerance; v += by) out.push_back(v);
    return out;
  }

  [[noreturn]] void fail(const std::string& reason) const { throw InputError(source_, line_, reason); }

 private:
  std::vector<double> list(std::string_view text, const char* column) const {
    text = trim(text);
    if (text.size() < 2 || text.front() != '[' || text.back() != ']') {
      fail(std::string(column) + " must be a bracketed list, got '" + std::string(text) + "'");
    }
    std::vector<double> out;
    for (std::string_view item : split(text.substr(1, text.size() - 2), ',')) out.push_back(number(item, column));
    return out;
  }

  const std::string& source_;
  int line_;
};

// True when the studs lie on the family's pitch: spaced by it, cell centres half a pitch in from the edge.
bool studs_on_pitch(const std::vector<double>& studs, double min_edge, double pitch) {
  for (double s : studs) {
    if (!is_multiple_of(s - min_edge - pitch / 2, pitch)) return false;
  }
  return true;
}

// The columns a table's header names; the 11-column format has no kind and target.
struct Columns {
  std::optional<std::size_t> kind;
  std::optional<std::size_t> target;
};

Columns read_header(std::string_view header) {
  Columns out;
  const std::vector<std::string_view> names = split(header, '\t');
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (trim(names[i]) == "kind") out.kind = i;
    if (trim(names[i]) == "target") out.target = i;
  }
  return out;
}

enum class RowKind { kBrick, kPlate, kBaseplate, kAlias, kNotBuildable, kFromGeometry };

RowKind parse_kind(std::string_view text, const RowParser& row) {
  text = trim(text);
  if (text == "brick") return RowKind::kBrick;
  if (text == "plate") return RowKind::kPlate;
  if (text == "baseplate") return RowKind::kBaseplate;
  if (text == "alias") return RowKind::kAlias;
  if (text == "not-buildable") return RowKind::kNotBuildable;
  row.fail("kind has '" + std::string(text) + "'; expected brick, plate, baseplate, alias or not-buildable");
}

// Levels and kind from the body height in the family's units (DUPLO: 4 base plate, 24 plate, a
// whole number of 24 a brick; System: 4 base plate, 8 plate, a whole number of 8 a brick).
void set_height(PartShape& shape, double height, const StudGridFamily& family, const RowParser& row) {
  const double level = family.level_ldu;
  const long levels = std::lround(height / level);
  if (std::abs(height - family.baseplate_ldu) < kTolerance) {
    shape.kind = PartKind::kBaseplate;
    shape.height_levels = 0;
  } else if (levels >= 1 && std::abs(height - static_cast<double>(levels) * level) < kTolerance) {
    shape.kind = std::abs(height - family.plate_ldu) < kTolerance ? PartKind::kPlate : PartKind::kBrick;
    shape.height_levels = static_cast<int>(levels);
  } else {
    std::ostringstream text;
    text << "body height " << height << " LDU is not a " << family.display_name << " height (" << family.baseplate_ldu
         << " base plate, a whole number of " << level << " otherwise)";
    row.fail(text.str());
  }
}

// The grid shape a row's geometry gives, or nothing when its studs are off the family's grid.
std::optional<PartShape> shape_from_geometry(const std::vector<std::string_view>& cells, const StudGridFamily& family,
                                             const RowParser& row) {
  const auto bx = row.range(cells[3], "bbox_x");
  const auto by = row.range(cells[4], "bbox_y");
  const auto bz = row.range(cells[5], "bbox_z");
  const double n_studs = row.number(cells[6], "n_top_studs");
  const std::vector<double> stud_x = row.studs(cells[8], "top_stud_x");
  const std::vector<double> stud_z = row.studs(cells[9], "top_stud_z");
  // Parts of another family (LEGO System's 20 LDU pitch in a DUPLO table) are not this one's.
  const double pitch = family.pitch_ldu;
  const bool on_grid = is_multiple_of(bx[1] - bx[0], pitch) && is_multiple_of(bz[1] - bz[0], pitch) && bx[1] > bx[0] &&
                       bz[1] > bz[0] && studs_on_pitch(stud_x, bx[0], pitch) && studs_on_pitch(stud_z, bz[0], pitch);
  if (!on_grid) return std::nullopt;
  PartShape shape;
  shape.studs_x = static_cast<int>(std::lround((bx[1] - bx[0]) / pitch));
  shape.studs_z = static_cast<int>(std::lround((bz[1] - bz[0]) / pitch));
  shape.brick_levels = family.brick_levels();
  shape.family = &family;
  set_height(shape, by[1], family, row);
  shape.studless_corners = shape.kind == PartKind::kBaseplate &&
                           std::lround(n_studs) == static_cast<long>(shape.studs_x) * shape.studs_z - 4;
  return shape;
}

bool kind_matches(RowKind kind, PartKind shape) {
  return (kind == RowKind::kBrick && shape == PartKind::kBrick) ||
         (kind == RowKind::kPlate && shape == PartKind::kPlate) ||
         (kind == RowKind::kBaseplate && shape == PartKind::kBaseplate);
}

// Physical lines joined into rows; a line that starts with a tab continues the row above it (a
// stray line break inside a cell: the shipped table once had CRs after its category column,
// which the compiler turned into line breaks in the embedded text).
std::vector<std::pair<int, std::string>> table_rows(std::string_view text) {
  std::vector<std::pair<int, std::string>> rows;
  int line_no = 0;
  for (std::string_view raw : split(text, '\n')) {
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
    ++line_no;
    if (!raw.empty() && raw.front() == '\t' && !rows.empty() && split(rows.back().second, '\t').size() < kColumns) {
      rows.back().second += raw;
      continue;
    }
    rows.emplace_back(line_no, std::string(raw));
  }
  return rows;
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_alnum(char c) { return is_digit(c) || (c >= 'a' && c <= 'z'); }

// True when `suffix` (after the p or d) is an LDraw pattern (1-4 letters or digits) or sticker (2-3 digits) code.
bool is_variant_code(char marker, std::string_view suffix) {
  if (suffix.empty() || suffix.size() > 4) return false;
  if (marker == 'p') return std::all_of(suffix.begin(), suffix.end(), is_alnum);
  return marker == 'd' && suffix.size() >= 2 && suffix.size() <= 3 &&
         std::all_of(suffix.begin(), suffix.end(), is_digit);
}

// levels / per_brick with up to three decimals: "2", "1.5", "0.667".
std::string brick_count(int levels, int per_brick) {
  if (per_brick <= 0 || levels % per_brick == 0) return std::to_string(per_brick <= 0 ? levels : levels / per_brick);
  std::ostringstream out;
  out << std::round(1000.0 * levels / per_brick) / 1000.0;
  return out.str();
}

}  // namespace

std::string part_lookup_key(std::string_view name) {
  name = trim(name);
  const std::size_t slash = name.find_last_of("/\\");
  if (slash != std::string_view::npos) {
    const std::string folder = normalise_part_name(name.substr(0, slash));  // its last folder, lower case
    if (folder == "s") return {};
  }
  std::string key = normalise_part_name(name);
  if (!key.empty() && key.find('.') == std::string::npos) key += ".dat";
  return key;
}

std::string variant_base(std::string_view key) {
  const std::size_t dot = key.rfind('.');
  const std::string_view stem = key.substr(0, dot);
  const std::string_view extension = dot == std::string_view::npos ? std::string_view() : key.substr(dot);
  for (std::size_t i = stem.size(); i-- > 1;) {
    if (!is_variant_code(stem[i], stem.substr(i + 1))) continue;
    const std::string_view base = stem.substr(0, i);
    if (std::any_of(base.begin(), base.end(), is_digit)) return std::string(base) + std::string(extension);
  }
  return {};
}

PartCatalogue PartCatalogue::builtin() {
  static const PartCatalogue catalogue = from_tsv(embedded::duplo_parts_tsv(), "duplo_parts.tsv");
  return catalogue;
}

PartCatalogue PartCatalogue::builtin_families() {
  static const PartCatalogue catalogue = [] {
    PartCatalogue both = builtin();
    both.merge(from_tsv(embedded::system_parts_tsv(), "system_parts.tsv", system_family()));
    return both;
  }();
  return catalogue;
}

PartCatalogue PartCatalogue::from_tsv(std::string_view text, const std::string& source_name,
                                      const StudGridFamily& family) {
  PartCatalogue catalogue;
  std::optional<Columns> columns;  // from the first non-empty row, which names the columns
  for (const auto& [row_line, raw] : table_rows(text)) {
    if (trim(raw).empty() || trim(raw).front() == '#') continue;
    if (!columns) {
      columns = read_header(raw);
      continue;
    }
    const RowParser row(source_name, row_line);
    const std::vector<std::string_view> cells = split(raw, '\t');
    const std::size_t needed = std::max({kColumns, columns->kind.value_or(0) + 1, columns->target.value_or(0) + 1});
    if (cells.size() < needed) {
      row.fail("expected " + std::to_string(needed) + " tab-separated columns, got " + std::to_string(cells.size()));
    }
    const std::string file = normalise_part_name(cells[0]);
    const std::string title(trim(cells[1]));
    if (file.empty()) row.fail("empty part file name");
    catalogue.known_[file] = title;
    const RowKind kind = columns->kind ? parse_kind(cells[*columns->kind], row) : RowKind::kFromGeometry;
    if (kind == RowKind::kNotBuildable) continue;
    if (kind == RowKind::kAlias) {
      const std::string target = columns->target ? normalise_part_name(cells[*columns->target]) : std::string();
      if (target.empty() || target == "-") row.fail("an alias row needs the part it stands for in its target column");
      catalogue.aliases_.push_back({file, title, target});
      continue;
    }
    std::optional<PartShape> shape = shape_from_geometry(cells, family, row);
    if (kind != RowKind::kFromGeometry && (!shape || !kind_matches(kind, shape->kind))) {
      row.fail("its kind says " + std::string(trim(cells[*columns->kind])) + " but its box and studs say otherwise");
    }
    if (!shape) continue;
    shape->file = file;
    shape->title = title;
    shape->canonical = file;
    catalogue.add_shape(std::move(*shape));
  }
  catalogue.resolve_aliases();
  return catalogue;
}

void PartCatalogue::add_shape(PartShape shape) {
  if (auto it = index_.find(shape.file); it != index_.end()) {
    shapes_[it->second] = std::move(shape);
    return;
  }
  index_.emplace(shape.file, shapes_.size());
  shapes_.push_back(std::move(shape));
}

// Aliases of the 11-column format by title ("=Duplo Brick  2 x  2" is the row titled
// "Duplo Brick  2 x  2"), then alias rows by their target: each gets its target's shape.
void PartCatalogue::resolve_aliases() {
  for (PartShape& shape : shapes_) {
    if (shape.canonical != shape.file || shape.title.empty() || shape.title.front() != '=') continue;
    const std::string target = shape.title.substr(1);
    for (const PartShape& other : shapes_) {
      if (other.title == target && other.canonical == other.file) {
        shape.canonical = other.file;
        break;
      }
    }
  }
  for (const AliasRow& alias : aliases_) {
    const PartShape* target = find_exact(alias.target);
    if (target == nullptr || target->file == alias.file) continue;  // known by title only
    PartShape shape = *target;
    shape.file = alias.file;
    shape.title = alias.title;
    add_shape(std::move(shape));
  }
}

void PartCatalogue::merge(const PartCatalogue& other) {
  for (const PartShape& shape : other.shapes_) add_shape(shape);
  for (const auto& [file, title] : other.known_) known_[file] = title;
  aliases_.insert(aliases_.end(), other.aliases_.begin(), other.aliases_.end());
  resolve_aliases();
}

const PartShape* PartCatalogue::find_exact(const std::string& key) const {
  auto it = index_.find(key);
  return it == index_.end() ? nullptr : &shapes_[it->second];
}

const PartShape* PartCatalogue::find(std::string_view name) const {
  for (std::string key = part_lookup_key(name); !key.empty(); key = variant_base(key)) {
    if (const PartShape* shape = find_exact(key)) return shape;
  }
  return nullptr;
}

std::string PartCatalogue::part_name(std::string_view name) const {
  const std::string key = part_lookup_key(name);
  const PartShape* shape = find_exact(key);
  return shape != nullptr && !shape->canonical.empty() ? shape->canonical : key;
}

std::string PartCatalogue::family_names() const {
  std::vector<const StudGridFamily*> seen;
  for (const PartShape& shape : shapes_) {
    if (std::find(seen.begin(), seen.end(), shape.family) == seen.end()) seen.push_back(shape.family);
  }
  std::string out;
  for (std::size_t k = 0; k < seen.size(); ++k) out += (k == 0 ? "" : " or ") + seen[k]->display_name;
  return out;
}

std::optional<std::string> PartCatalogue::known_title(std::string_view name) const {
  for (std::string key = part_lookup_key(name); !key.empty(); key = variant_base(key)) {
    if (auto it = known_.find(key); it != known_.end()) return it->second;
  }
  return std::nullopt;
}

std::string describe_shape(const PartShape& shape) {
  const int a = std::min(shape.studs_x, shape.studs_z);
  const int b = std::max(shape.studs_x, shape.studs_z);
  std::string s = std::to_string(a) + "x" + std::to_string(b);
  switch (shape.kind) {
    case PartKind::kBaseplate:
      return s + " base plate";
    case PartKind::kPlate:
      return s + " plate";
    case PartKind::kBrick:
      // in standard bricks: DUPLO "2x2x2" for four levels, "2x4x1.5" for three; System "1x1x0.667"
      if (shape.height_levels != shape.brick_levels) s += "x" + brick_count(shape.height_levels, shape.brick_levels);
      return s + " brick";
  }
  return s;
}

}  // namespace fabplan::studgrid
