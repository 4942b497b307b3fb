#include "fabplan/formats/apex_mr.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "fabplan/core/input_error.hpp"
#include "fabplan/formats/json_lines.hpp"
#include "fabplan/io/file_read.hpp"
#include "fabplan/io/json_input.hpp"

namespace fabplan::formats {
namespace {

using nlohmann::json;

constexpr int kMaxLevel = 128;  // far above any task (the tallest, guitar, reaches 20)

// One file being read: its problems, collected, and where its keys are.
class EntryReader {
 public:
  EntryReader(std::string_view text, std::string file) : file_(std::move(file)), lines_(json_key_lines(text)) {}

  void problem(const std::string& path, const std::string& reason) {
    const std::string what = path.find('.') == std::string::npos ? "entry " + path : path;
    problems_.add(file_, line_of_field(lines_, path), what + ": " + reason);
  }
  [[nodiscard]] int line(const std::string& path) const { return line_of_field(lines_, path); }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] bool ok() const { return problems_.empty(); }
  void throw_if_any() const { problems_.throw_if_any(); }

  // entry[name] as a whole number, or a problem named by its path.
  std::optional<int> whole_number(const json& entry, const std::string& key, const std::string& name) {
    const std::string path = key + "." + name;
    const auto it = entry.find(name);
    if (it == entry.end()) {
      problem(path, "missing");
      return std::nullopt;
    }
    if (it->is_number_integer() && *it >= -1000000 && *it <= 1000000) return it->get<int>();
    problem(path, "expected a whole number, found " + it->dump());
    return std::nullopt;
  }

 private:
  std::string file_;
  std::unordered_map<std::string, int> lines_;
  InputProblems problems_;
};

const json& top_object(const json& doc, const std::string& file, const std::string& what) {
  if (!doc.is_object() || doc.empty()) throw InputError(file, 1, "expected " + what + " (a JSON object of entries)");
  return doc;
}

std::optional<int> parse_int(std::string_view s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

// "b12_3" -> 12. After the '_' any name: a number, or "station1" for a place big_chair's set-up
// restocks from (APEX-MR's Lego::brick_dimension_from_name reads only the id).
std::optional<int> setup_key_brick_id(const std::string& key) {
  const std::size_t dash = key.find('_');
  if (key.size() < 4 || key[0] != 'b' || dash == std::string::npos || dash + 1 == key.size()) return std::nullopt;
  return parse_int(std::string_view(key).substr(1, dash - 1));
}

// The fields every brick entry has: x, y, z, ori, checked against the plate and the library.
void read_placement(EntryReader& r, const json& entry, ApexBrick& b, bool& good) {
  const auto x = r.whole_number(entry, b.key, "x");
  const auto y = r.whole_number(entry, b.key, "y");
  const auto z = r.whole_number(entry, b.key, "z");
  const auto ori = r.whole_number(entry, b.key, "ori");
  good = good && x && y && z && ori;
  if (ori && *ori != 0 && *ori != 1) {
    r.problem(b.key + ".ori",
              "expected 0 or 1 (APEX-MR's code places a brick only as 0 or 1), found " + std::to_string(*ori));
    good = false;
  }
  if (z && (*z < 1 || *z > kMaxLevel)) {
    r.problem(b.key + ".z",
              "the level must be 1 (on the plate) to " + std::to_string(kMaxLevel) + ", found " + std::to_string(*z));
    good = false;
  }
  if (!good) return;
  b.x = *x;
  b.y = *y;
  b.level = *z;
  b.ori = *ori == 1 ? ApexOrientation::kHeightAlongY : ApexOrientation::kHeightAlongX;
  if (b.x < 0 || b.y < 0 || b.x + b.size_x() > kApexPlateStuds || b.y + b.size_y() > kApexPlateStuds) {
    r.problem(b.key, "the " + std::to_string(b.size_x()) + "x" + std::to_string(b.size_y()) + " brick at x " +
                         std::to_string(b.x) + ", y " + std::to_string(b.y) + " leaves the " +
                         std::to_string(kApexPlateStuds) + "x" + std::to_string(kApexPlateStuds) + " plate");
    good = false;
  }
}

// The library's size for `id`, refused when missing or without an LDraw brick.
std::optional<ApexBrickSize> size_of(EntryReader& r, const ApexLibrary& library, int id, const std::string& path) {
  const auto it = library.find(id);
  if (it == library.end()) {
    r.problem(path, "brick_id " + std::to_string(id) + " is not in the library (lego_library.json)");
    return std::nullopt;
  }
  if (!system_brick_part(it->second.height, it->second.width)) {
    r.problem(path, "brick_id " + std::to_string(id) + " is " + std::to_string(it->second.height) + "x" +
                        std::to_string(it->second.width) + ", which is no LEGO System brick (there are " +
                        system_brick_sizes() + ")");
    return std::nullopt;
  }
  return it->second;
}

void sort_by_line(ApexModel& model) {
  std::stable_sort(model.bricks.begin(), model.bricks.end(),
                   [](const ApexBrick& a, const ApexBrick& b) { return a.line < b.line; });
}

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }
std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

bool is_file(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec);
}

ApexLibrary library_for(const std::string& path) {
  const std::optional<std::string> lib = apex_library_beside(path);
  if (!lib) {
    throw InputError(path, 0,
                     "an APEX-MR file needs its brick library: lego_library.json in the folder above it or beside it");
  }
  return read_apex_library(*lib);
}

const std::string kSourceNote =
    "// data: APEX-MR, github.com/intelligent-control-lab/APEX-MR, MIT licence, (c) 2025 Intelligent Control Lab";
const std::string kMappingNote =
    "// footprints as APEX-MR's Lego::calc_brick_loc places them (docs/formats.md); its hints are left out";

}  // namespace

StudBrick ApexBrick::footprint(const std::string& file) const {
  StudBrick b;
  b.x = x;
  b.y = y;
  b.level = level;
  b.size_x = size_x();
  b.size_y = size_y();
  b.colour = fixed ? 71 : colour_for_size(size.height, size.width);
  b.note = file_name(file) + ":" + std::to_string(line) + " \"" + key + "\" brick_id " + std::to_string(brick_id) +
           " x " + std::to_string(x) + " y " + std::to_string(y) + " z " + std::to_string(level) + " ori " +
           std::to_string(static_cast<int>(ori)) + (fixed ? " fixed" : "");
  return b;
}

ApexLibrary parse_apex_library(std::string_view text, const std::string& file) {
  const json doc = io::parse_json_text(text, file);
  EntryReader r(text, file);
  ApexLibrary out;
  for (const auto& [key, entry] : top_object(doc, file, "an APEX-MR brick library").items()) {
    const std::optional<int> id = parse_int(key);
    if (!id) {
      r.problem(key, "a brick_id must be a whole number");
      continue;
    }
    if (!entry.is_object()) {
      r.problem(key, "expected an object with height and width");
      continue;
    }
    const auto h = r.whole_number(entry, key, "height");
    const auto w = r.whole_number(entry, key, "width");
    if (!h || !w) continue;
    if (*h < 1 || *w < 1 || *h > kApexPlateStuds || *w > kApexPlateStuds) {
      r.problem(key, "height and width must be 1 to " + std::to_string(kApexPlateStuds) + " studs");
      continue;
    }
    out[*id] = ApexBrickSize{*h, *w};
  }
  r.throw_if_any();
  return out;
}

ApexLibrary read_apex_library(const std::string& path) { return parse_apex_library(io::read_input_file(path), path); }

std::optional<std::string> apex_library_beside(const std::string& model_path) {
  const std::filesystem::path folder = std::filesystem::path(model_path).parent_path();
  for (const std::filesystem::path& p : {folder.parent_path() / "lego_library.json", folder / "lego_library.json"}) {
    if (is_file(p)) return p.string();
  }
  return std::nullopt;
}

std::optional<std::string> apex_env_setup_for_task(const std::string& task_path) {
  const std::filesystem::path task(task_path);
  const std::filesystem::path setup =
      task.parent_path().parent_path() / "env_setup" / ("env_setup_" + task.filename().string());
  if (is_file(setup)) return setup.string();
  return std::nullopt;
}

ApexModel parse_apex_task(std::string_view text, const std::string& file, const ApexLibrary& library) {
  const json doc = io::parse_json_text(text, file);
  EntryReader r(text, file);
  ApexModel model{ApexFileKind::kTask, file, {}};
  for (const auto& [key, entry] : top_object(doc, file, "an APEX-MR assembly task").items()) {
    if (!entry.is_object()) {
      r.problem(key, "expected a brick (an object with x, y, z, brick_id, ori)");
      continue;
    }
    ApexBrick b;
    b.key = key;
    b.line = r.line(key);
    const auto id = r.whole_number(entry, key, "brick_id");
    const auto size = id ? size_of(r, library, *id, key + ".brick_id") : std::nullopt;
    bool good = size.has_value();
    if (size) {
      b.brick_id = *id;
      b.size = *size;
    }
    read_placement(r, entry, b, good);
    if (good) model.bricks.push_back(std::move(b));
  }
  r.throw_if_any();
  sort_by_line(model);
  return model;
}

ApexModel parse_apex_env_setup(std::string_view text, const std::string& file, const ApexLibrary& library) {
  const json doc = io::parse_json_text(text, file);
  EntryReader r(text, file);
  ApexModel model{ApexFileKind::kEnvSetup, file, {}};
  for (const auto& [key, entry] : top_object(doc, file, "an APEX-MR environment set-up").items()) {
    const std::optional<int> id = setup_key_brick_id(key);
    if (!id || !entry.is_object()) {
      r.problem(key, "expected a brick named b<brick_id>_<name> (an object with x, y, z, ori)");
      continue;
    }
    ApexBrick b;
    b.key = key;
    b.line = r.line(key);
    const auto size = size_of(r, library, *id, key);
    bool good = size.has_value();
    if (size) {
      b.brick_id = *id;
      b.size = *size;
    }
    if (const auto f = entry.find("fixed"); f != entry.end()) {
      if (f->is_boolean()) {
        b.fixed = f->get<bool>();
      } else {
        r.problem(key + ".fixed", "expected true or false, found " + f->dump());
        good = false;
      }
    }
    read_placement(r, entry, b, good);
    if (good) model.bricks.push_back(std::move(b));
  }
  r.throw_if_any();
  sort_by_line(model);
  return model;
}

StudStructure apex_goal_structure(const ApexModel& task, const ApexModel* env_setup) {
  StudStructure out{kApexPlateStuds, {}};
  if (env_setup != nullptr) {
    for (const ApexBrick& b : env_setup->bricks) {
      if (b.fixed) out.bricks.push_back(b.footprint(env_setup->file));
    }
  }
  for (const ApexBrick& b : task.bricks) out.bricks.push_back(b.footprint(task.file));
  return out;
}

StudStructure apex_setup_structure(const ApexModel& env_setup) {
  StudStructure out{kApexPlateStuds, {}};
  for (const ApexBrick& b : env_setup.bricks) out.bricks.push_back(b.footprint(env_setup.file));
  return out;
}

std::string apex_task_ldraw(std::string_view text, const std::string& path) {
  const ApexLibrary library = library_for(path);
  const ApexModel task = parse_apex_task(text, path, library);
  std::optional<ApexModel> setup;
  if (const auto setup_path = apex_env_setup_for_task(path)) {
    setup = parse_apex_env_setup(io::read_input_file(*setup_path), *setup_path, library);
  }
  const StudStructure goal = apex_goal_structure(task, setup ? &*setup : nullptr);
  const std::size_t pedestal = goal.bricks.size() - task.bricks.size();
  std::vector<std::string> header{
      stem(path) + " (APEX-MR assembly task, as LDraw)", "Name: " + stem(path) + ".ldr", "Author: fabplan convert",
      "// from: " + file_name(path) + ", " + std::to_string(task.bricks.size()) + " bricks on a 48x48 base plate"};
  if (pedestal > 0) {
    header.push_back("// with the " + std::to_string(pedestal) + " fixed bricks of " + file_name(setup->file) +
                     " it stands on");
  }
  header.push_back(kSourceNote);
  header.push_back(kMappingNote);
  return structure_ldraw(goal, header);
}

std::string apex_env_setup_ldraw(std::string_view text, const std::string& path) {
  const ApexModel setup = parse_apex_env_setup(text, path, library_for(path));
  const std::vector<std::string> header{
      stem(path) + " (APEX-MR start layout, as LDraw)",
      "Name: " + stem(path) + ".ldr",
      "Author: fabplan convert",
      "// from: " + file_name(path) + ", " + std::to_string(setup.bricks.size()) +
          " bricks on the 48x48 plate (APEX-MR's storage plate is its assembly plate)",
      kSourceNote,
      kMappingNote};
  return structure_ldraw(apex_setup_structure(setup), header);
}

}  // namespace fabplan::formats
