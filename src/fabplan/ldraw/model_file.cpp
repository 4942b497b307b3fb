#include "fabplan/ldraw/model_file.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <unordered_map>

#include "fabplan/core/input_error.hpp"
#include "fabplan/io/file_read.hpp"
#include "fabplan/ldraw/pose_math.hpp"

namespace fabplan::ldraw {
namespace {

constexpr int kMaxDepth = 32;
constexpr double kPositionSnap = 0.05;  // LDU
constexpr double kMatrixSnap = 1e-3;
constexpr std::size_t kType1Fields = 15;

using pose_math::Mat3;
using pose_math::multiply;
using pose_math::transform;
using pose_math::Vec3;

constexpr Mat3 kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1};

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Submodel names compare case-insensitively and with either slash.
std::string submodel_key(std::string_view name) {
  std::string key = lower(trim(name));
  std::replace(key.begin(), key.end(), '\\', '/');
  return key;
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

bool is_model_name(std::string_view name) {
  const std::string lowered = lower(name);
  return ends_with(lowered, ".ldr") || ends_with(lowered, ".mpd");
}

double snap_position(double v) {
  const double r = std::round(v);
  return (std::abs(v - r) <= kPositionSnap ? r : v) + 0.0;  // + 0.0 turns -0 into 0
}

double snap_matrix(double v) {
  for (double t : {-1.0, 0.0, 1.0}) {
    if (std::abs(v - t) <= kMatrixSnap) return t + 0.0;
  }
  return v;
}

template <std::size_t N>
bool all_finite(const std::array<double, N>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

struct SourceLine {
  int file_line = 0;   // 1-based in the whole file
  int block_line = 0;  // 1-based within its FILE block (the "0 FILE" line is 1); == file_line in an .ldr
  std::string_view text;
};

struct Type1 {
  int colour = 16;
  Vec3 position{};
  Mat3 matrix{};
  std::string name;  // as written (may contain spaces)
};

// A type-1 line, read once however often its block is used.
struct Reference {
  int file_line = 0;
  int block_line = 0;
  Type1 ref;
};

struct Block {
  std::string name;
  std::vector<SourceLine> lines;
  bool packed_part = false;                      // a part carried in the file, not a submodel
  std::optional<std::vector<Reference>> parsed;  // its good type-1 lines, once first used
};

// Splits off whitespace-separated tokens; the rest after the last one is the file name.
// nullopt, with the reason in `error`, for a line that is not a well-formed type-1 line.
std::optional<Type1> parse_type1(std::string_view text, std::string& error) {
  std::vector<std::string_view> tokens;
  std::size_t pos = 0;
  while (tokens.size() < kType1Fields - 1) {
    while (pos < text.size() && is_space(text[pos])) ++pos;
    if (pos >= text.size()) break;
    const std::size_t start = pos;
    while (pos < text.size() && !is_space(text[pos])) ++pos;
    tokens.push_back(text.substr(start, pos - start));
  }
  const std::string_view name = trim(text.substr(std::min(pos, text.size())));
  const std::size_t count = tokens.size() + (name.empty() ? 0 : 1);
  if (count < kType1Fields) {
    error =
        "malformed part line: expected 15 fields (1 colour x y z a b c d e f g h i file), got " + std::to_string(count);
    return std::nullopt;
  }
  Type1 out;
  {
    std::string_view c = tokens[1];
    int base = 10;
    if (c.size() > 2 && c[0] == '0' && (c[1] == 'x' || c[1] == 'X')) {  // direct colours 0x2RRGGBB
      c.remove_prefix(2);
      base = 16;
    }
    const auto [ptr, ec] = std::from_chars(c.data(), c.data() + c.size(), out.colour, base);
    if (ec != std::errc() || ptr != c.data() + c.size()) {
      error = "malformed part line: colour '" + std::string(tokens[1]) + "' is not an integer";
      return std::nullopt;
    }
  }
  static constexpr const char* kNames[] = {"x", "y", "z", "a", "b", "c", "d", "e", "f", "g", "h", "i"};
  for (std::size_t k = 0; k < 12; ++k) {
    const std::string_view t = tokens[2 + k];
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v)) {
      error = std::string("malformed part line: ") + kNames[k] + " '" + std::string(t) + "' is not a number";
      return std::nullopt;
    }
    if (k < 3) {
      out.position[k] = snap_position(v);
    } else {
      out.matrix[k - 3] = snap_matrix(v);
    }
  }
  out.name = std::string(name);
  return out;
}

// True for lines the reader never needs again: blank lines, comments and meta commands (type 0),
// and geometry (types 2-5). Everything else (type 1, and lines to report as unrecognised) is kept.
bool is_ignored_line(std::string_view t) {
  if (t.empty()) return true;
  const bool known_type = t[0] == '0' || (t[0] >= '2' && t[0] <= '5');
  return known_type && (t.size() == 1 || is_space(t[1]));
}

// The words after a type-0 line's "0", or nullopt for another line.
std::optional<std::string_view> meta_words(std::string_view line) {
  const std::string_view t = trim(line);
  if (t.size() < 2 || t[0] != '0' || !is_space(t[1])) return std::nullopt;
  return trim(t.substr(1));
}

// "0 FILE name" -> name.
std::optional<std::string_view> file_block_name(std::string_view line) {
  const auto t = meta_words(line);
  if (!t || t->size() < 5 || lower(t->substr(0, 4)) != "file" || !is_space((*t)[4])) return std::nullopt;
  return trim(t->substr(5));
}

bool is_nofile(std::string_view line) {
  const auto t = meta_words(line);
  return t && lower(*t) == "nofile";
}

// "0 !LDRAW_ORG Unofficial_Part UPDATE 2004-01" (or the older "0 LDRAW_ORG ...") says what a file
// is: true for the parts and their pieces (part, subpart, primitive, shortcut, alias, physical
// colour), false for a model, nullopt for another line.
std::optional<bool> ldraw_org_is_part(std::string_view line) {
  const auto t = meta_words(line);
  if (!t) return std::nullopt;
  std::string words = lower(*t);
  if (words.rfind("!ldraw_org", 0) == 0) {
    words.erase(0, 10);
  } else if (words.rfind("ldraw_org", 0) == 0) {
    words.erase(0, 9);
  } else {
    return std::nullopt;
  }
  std::string_view type = trim(words);
  if (type.rfind("unofficial", 0) == 0) type = trim(type.substr(10));  // "Unofficial Part" (older files)
  if (!type.empty() && type[0] == '_') type.remove_prefix(1);          // "Unofficial_Part"
  type = type.substr(0, std::min(type.find_first_of(" \t"), type.size()));
  static constexpr std::string_view kPartTypes[] = {"part",        "subpart",      "primitive",
                                                    "8_primitive", "48_primitive", "shortcut",
                                                    "alias",       "part_alias",   "shortcut_alias"};
  return std::find(std::begin(kPartTypes), std::end(kPartTypes), type) != std::end(kPartTypes);
}

// Calls visit(line_number, text) for each line, without its line break (\n or \r\n).
template <typename Visit>
void for_each_line(std::string_view text, Visit&& visit) {
  int number = 0;
  while (true) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    visit(++number, line);
    if (end == std::string_view::npos) return;
    text.remove_prefix(end + 1);
  }
}

class Reader {
 public:
  Reader(std::string_view text, const std::string& path, const LdrawReadOptions& options)
      : path_(path), options_(options), is_part_name_(options.is_part_name) {
    split_blocks(text);
  }

  LdrawModel read() {
    LdrawModel model;
    model.path = path_;
    if (!blocks_.empty()) {
      on_stack_.assign(blocks_.size(), false);
      expand(0, Vec3{}, kIdentity, 16, "", 0, model.parts);
    }
    if (options_.keep_going) {
      model.problems = std::move(problems_);
    } else {
      problems_.throw_if_any();
    }
    return model;
  }

 private:
  void split_blocks(std::string_view text) {
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 BOM
    bool mpd = false;
    for_each_line(text, [&](int, std::string_view line) { mpd = mpd || file_block_name(line).has_value(); });
    if (!mpd) {
      blocks_.push_back(Block{path_, {}, false, std::nullopt});
      for_each_line(text, [&](int n, std::string_view line) { keep(blocks_.back(), n, n, line); });
      return;
    }
    constexpr std::size_t kNone = static_cast<std::size_t>(-1);  // lines outside any block
    std::size_t current = kNone;
    int start = 0;
    for_each_line(text, [&](int n, std::string_view line) {
      if (auto name = file_block_name(line)) {
        current = blocks_.size();
        // The main model (the first block) is never a part; the others are when their name says so.
        const bool known = current > 0 && !is_model_name(*name) && is_part_name_ && is_part_name_(std::string(*name));
        blocks_.push_back(Block{std::string(*name), {}, known, std::nullopt});
        index_.try_emplace(submodel_key(*name), current);  // the first block of a name is the one used
        start = n;
      } else if (is_nofile(line)) {
        current = kNone;
      } else if (current != kNone) {
        Block& block = blocks_[current];
        // A name ending .ldr or .mpd is a model's whatever its header says (write_ldraw would
        // otherwise write a part that reads back as a missing submodel).
        if (const auto part = ldraw_org_is_part(line); part && *part && current > 0 && !is_model_name(block.name)) {
          block.packed_part = true;
        }
        // A packed part's geometry and primitives are never read: its lines are not kept.
        if (!block.packed_part) keep(block, n, n - start + 1, line);
      }
    });
    for (Block& block : blocks_) {
      if (block.packed_part) block.lines.clear();  // lines kept before its !LDRAW_ORG line
    }
  }

  static void keep(Block& block, int file_line, int block_line, std::string_view line) {
    if (!is_ignored_line(trim(line))) block.lines.push_back({file_line, block_line, line});
  }

  std::optional<std::size_t> find_block(std::string_view name) const {
    const auto it = index_.find(submodel_key(name));
    if (it == index_.end()) return std::nullopt;
    return it->second;
  }

  // A block's type-1 lines, read the first time it is used; each bad line is named once.
  const std::vector<Reference>& references(std::size_t block_index) {
    Block& block = blocks_[block_index];
    if (block.parsed) return *block.parsed;
    std::vector<Reference> out;
    out.reserve(block.lines.size());
    std::string error;
    for (const SourceLine& line : block.lines) {
      const std::string_view t = trim(line.text);
      if (t[0] != '1' || (t.size() > 1 && !is_space(t[1]))) {
        problems_.add(path_, line.file_line, "unrecognised line (an LDraw line starts with its type 0-5)");
        continue;
      }
      if (auto ref = parse_type1(t, error)) {
        out.push_back({line.file_line, line.block_line, std::move(*ref)});
      } else {
        problems_.add(path_, line.file_line, error);
      }
    }
    block.lines = {};  // read: the text is not needed again
    return block.parsed.emplace(std::move(out));
  }

  // The expansion is counted as it goes, before memory is spent: a small file whose submodels
  // use each other many times over would otherwise expand to billions of parts.
  void count_expanded(int line) {
    if (++expanded_ > options_.max_parts) {
      problems_.throw_with(path_, line,
                           "the model expands to more than " + std::to_string(options_.max_parts) +
                               " parts and submodel references (submodels used many times over); raise the cap "
                               "with --max-parts N");
    }
  }

  [[noreturn]] void fail_cycle(std::size_t sub, int line) {
    std::string chain;
    for (std::size_t k : stack_) chain += blocks_[k].name + " -> ";
    problems_.throw_with(path_, line, "submodel cycle: " + chain + blocks_[sub].name);
  }

  void expand(std::size_t block_index, const Vec3& position, const Mat3& matrix, int colour, const std::string& prefix,
              int depth, std::vector<LdrawPart>& out) {
    on_stack_[block_index] = true;
    stack_.push_back(block_index);
    for (const Reference& line : references(block_index)) {
      count_expanded(line.file_line);
      const Type1& ref = line.ref;
      const int world_colour = ref.colour == 16 ? colour : ref.colour;
      Vec3 world_position = transform(matrix, ref.position, position);
      Mat3 world_matrix = multiply(matrix, ref.matrix);
      for (double& v : world_position) v = snap_position(v);
      for (double& v : world_matrix) v = snap_matrix(v);
      if (!all_finite(world_position) || !all_finite(world_matrix)) {
        problems_.add(path_, line.file_line,
                      "the part's place in the main model is out of range (the submodels' transforms multiply "
                      "beyond any number)");
        continue;
      }
      const std::string id = prefix + std::to_string(line.block_line);
      const auto sub = find_block(ref.name);
      if (sub && !blocks_[*sub].packed_part) {
        if (on_stack_[*sub]) fail_cycle(*sub, line.file_line);
        if (depth + 1 > kMaxDepth) {
          problems_.throw_with(path_, line.file_line,
                               "submodels nested deeper than " + std::to_string(kMaxDepth) + " levels");
        }
        expand(*sub, world_position, world_matrix, world_colour, id + "/", depth + 1, out);
        continue;
      }
      if (!sub && is_model_name(ref.name)) {
        problems_.throw_with(path_, line.file_line,
                             "submodel '" + ref.name + "' not found (no '0 FILE " + ref.name + "' block in this file)");
      }
      LdrawPart part;
      part.id = id;
      part.file = path_;
      part.line = line.file_line;
      part.part = normalise_part_name(sub ? blocks_[*sub].name : ref.name);
      part.colour = world_colour;
      part.position = world_position;
      part.matrix = world_matrix;
      out.push_back(std::move(part));
    }
    stack_.pop_back();
    on_stack_[block_index] = false;
  }

  std::string path_;
  LdrawReadOptions options_;
  const std::function<bool(const std::string&)>& is_part_name_;
  std::vector<Block> blocks_;                           // the first is the main model
  std::unordered_map<std::string, std::size_t> index_;  // submodel key -> block
  std::vector<bool> on_stack_;                          // blocks being expanded (a cycle's test)
  std::vector<std::size_t> stack_;                      // the same, in order (the cycle's message)
  std::size_t expanded_ = 0;
  InputProblems problems_;
};

std::string format_number(double v) {
  v = v + 0.0;
  if (std::abs(v - std::round(v)) < 1e-9 && std::abs(v) < 1e15) {
    return std::to_string(static_cast<long long>(std::llround(v)));
  }
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  (void)ec;
  return std::string(buffer, ptr);
}

}  // namespace

LdrawModel read_model_file(const std::string& path, const LdrawReadOptions& options) {
  return parse_model(io::read_input_file(path), path, options);
}

LdrawModel parse_model(std::string_view text, const std::string& display_name, const LdrawReadOptions& options) {
  Reader reader(text, display_name, options);
  return reader.read();
}

std::string write_ldraw(const std::vector<LdrawPart>& parts, const std::string& title) {
  std::string clean = title;
  std::replace(clean.begin(), clean.end(), '\n', ' ');
  std::replace(clean.begin(), clean.end(), '\r', ' ');
  std::string out = "0 " + clean + "\n0 Name: " + clean + "\n";
  for (const LdrawPart& part : parts) {
    out += "1 " + std::to_string(part.colour);
    for (double v : part.position) out += " " + format_number(v);
    for (double v : part.matrix) out += " " + format_number(v);
    out += " " + part.part + "\n";
  }
  return out;
}

std::string normalise_part_name(std::string_view name) {
  name = trim(name);
  const std::size_t slash = name.find_last_of("/\\");
  if (slash != std::string_view::npos) name.remove_prefix(slash + 1);
  std::string out(name);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

}  // namespace fabplan::ldraw
