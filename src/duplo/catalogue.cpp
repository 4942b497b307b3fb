#include "duplo/catalogue.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <utility>

#include "core/input_error.hpp"
#include "duplo/embedded_data.hpp"

namespace fabplan::duplo {
namespace {

constexpr double kPitch = 40.0;      // stud spacing, LDU
constexpr double kTolerance = 1e-6;  // for values read from the table
constexpr std::size_t kColumns = 11;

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

bool is_multiple_of_pitch(double v) { return std::abs(v / kPitch - std::round(v / kPitch)) < kTolerance; }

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

// True when the studs lie on the DUPLO pitch: spacing 40 and cell centres 20 LDU in from the edge.
bool studs_on_pitch(const std::vector<double>& studs, double min_edge) {
  for (double s : studs) {
    if (!is_multiple_of_pitch(s - min_edge - kPitch / 2)) return false;
  }
  return true;
}

void resolve_aliases(std::vector<PartShape>& shapes) {
  for (PartShape& shape : shapes) {
    shape.canonical = shape.file;
    if (shape.title.empty() || shape.title.front() != '=') continue;
    const std::string target = shape.title.substr(1);
    for (const PartShape& other : shapes) {
      if (other.title == target) {
        shape.canonical = other.file;
        break;
      }
    }
  }
}

}  // namespace

std::string normalise_part_name(std::string_view name) {
  name = trim(name);
  const std::size_t slash = name.find_last_of("/\\");
  if (slash != std::string_view::npos) name.remove_prefix(slash + 1);
  std::string out(name);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

PartCatalogue PartCatalogue::builtin() {
  static const PartCatalogue catalogue = from_tsv(embedded::duplo_parts_tsv(), "duplo_parts.tsv");
  return catalogue;
}

PartCatalogue PartCatalogue::from_tsv(std::string_view text, const std::string& source_name) {
  PartCatalogue catalogue;
  // Physical lines; a line that starts with a tab continues the row above it (a stray
  // line break inside a cell: the shipped table has CRs after its category column, which
  // the compiler turns into line breaks in the embedded text).
  std::vector<std::pair<int, std::string>> rows;
  int line_no = 0;
  for (std::string_view raw : split(text, '\n')) {
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
    if (!raw.empty() && raw.front() == '\t' && !rows.empty() && split(rows.back().second, '\t').size() < kColumns) {
      rows.back().second += raw;
      continue;
    }
    rows.emplace_back(++line_no, std::string(raw));
  }
  bool header = true;
  for (const auto& [row_line, raw] : rows) {
    if (trim(raw).empty() || trim(raw).front() == '#') continue;
    if (header) {  // the first non-empty row names the columns
      header = false;
      continue;
    }
    const RowParser row(source_name, row_line);
    const std::vector<std::string_view> cells = split(raw, '\t');
    if (cells.size() < kColumns) {
      row.fail("expected " + std::to_string(kColumns) + " tab-separated columns, got " + std::to_string(cells.size()));
    }
    PartShape shape;
    shape.file = normalise_part_name(cells[0]);
    shape.title = std::string(trim(cells[1]));
    if (shape.file.empty()) row.fail("empty part file name");
    catalogue.known_.push_back({shape.file, shape.title});
    const auto bx = row.range(cells[3], "bbox_x");
    const auto by = row.range(cells[4], "bbox_y");
    const auto bz = row.range(cells[5], "bbox_z");
    const double n_studs = row.number(cells[6], "n_top_studs");
    const std::vector<double> stud_x = row.studs(cells[8], "top_stud_x");
    const std::vector<double> stud_z = row.studs(cells[9], "top_stud_z");

    // LEGO System parts (20 LDU pitch) and anything else off the DUPLO grid are not ours.
    const bool on_grid = is_multiple_of_pitch(bx[1] - bx[0]) && is_multiple_of_pitch(bz[1] - bz[0]) && bx[1] > bx[0] &&
                         bz[1] > bz[0] && studs_on_pitch(stud_x, bx[0]) && studs_on_pitch(stud_z, bz[0]);
    if (!on_grid) continue;
    shape.studs_x = static_cast<int>(std::lround((bx[1] - bx[0]) / kPitch));
    shape.studs_z = static_cast<int>(std::lround((bz[1] - bz[0]) / kPitch));

    const long height = std::lround(by[1]);
    if (std::abs(by[1] - static_cast<double>(height)) > kTolerance) row.fail("bbox_y maximum is not an integer");
    switch (height) {
      case 4:
        shape.kind = PartKind::kBaseplate;
        shape.height_levels = 0;
        break;
      case 24:
        shape.kind = PartKind::kPlate;
        shape.height_levels = 1;
        break;
      case 48:
        shape.kind = PartKind::kBrick;
        shape.height_levels = 2;
        break;
      case 96:
        shape.kind = PartKind::kBrick;
        shape.height_levels = 4;
        break;
      default:
        row.fail("body height " + std::to_string(height) +
                 " LDU is not a DUPLO height (4 base plate, 24 plate, 48 or 96 brick)");
    }
    shape.studless_corners = shape.kind == PartKind::kBaseplate &&
                             std::lround(n_studs) == static_cast<long>(shape.studs_x) * shape.studs_z - 4;
    catalogue.shapes_.push_back(std::move(shape));
  }
  resolve_aliases(catalogue.shapes_);
  return catalogue;
}

void PartCatalogue::merge(const PartCatalogue& other) {
  for (const PartShape& shape : other.shapes_) {
    auto it = std::find_if(shapes_.begin(), shapes_.end(), [&](const PartShape& s) { return s.file == shape.file; });
    if (it != shapes_.end()) {
      *it = shape;
    } else {
      shapes_.push_back(shape);
    }
  }
  for (const KnownPart& part : other.known_) known_.push_back(part);
  resolve_aliases(shapes_);
}

const PartShape* PartCatalogue::find(std::string_view name) const {
  const std::string key = normalise_part_name(name);
  for (const PartShape& shape : shapes_) {
    if (shape.file == key) return &shape;
  }
  return nullptr;
}

std::optional<std::string> PartCatalogue::known_title(std::string_view name) const {
  const std::string key = normalise_part_name(name);
  for (auto it = known_.rbegin(); it != known_.rend(); ++it) {  // a merged table's row wins
    if (it->file == key) return it->title;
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
      if (shape.height_levels != 2) s += "x" + std::to_string(shape.height_levels / 2);
      return s + " brick";
  }
  return s;
}

}  // namespace fabplan::duplo
