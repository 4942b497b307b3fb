#include "fabplan/ldraw/measure.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "fabplan/core/input_error.hpp"
#include "fabplan/io/file_read.hpp"

namespace fabplan::ldraw {
namespace {

// Collects points once each (to a thousandth of an LDU), so a part's many copies of the same
// cylinder edge do not grow the cache.
class PointSet {
 public:
  void add(const Vec3& p) {
    const Key key{std::llround(p.x * 1000.0), std::llround(p.y * 1000.0), std::llround(p.z * 1000.0)};
    if (seen_.insert(key).second) points_.push_back(p);
  }
  [[nodiscard]] std::vector<Vec3> take() { return std::move(points_); }

 private:
  struct Key {
    long long x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ULL;
      h ^= static_cast<std::uint64_t>(k.y) + 0x7F4A7C159E3779B9ULL + (h << 6) + (h >> 2);
      h ^= static_cast<std::uint64_t>(k.z) + 0x94D049BB133111EBULL + (h << 6) + (h >> 2);
      return static_cast<std::size_t>(h);
    }
  };
  std::unordered_set<Key, KeyHash> seen_;
  std::vector<Vec3> points_;
};

Vec3 unit(const Vec3& v) {
  const double length = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  if (length == 0.0) return v;
  return {v.x / length, v.y / length, v.z / length};
}

std::string file_name_of(const std::string& key) {
  const std::size_t slash = key.find_last_of('/');
  return slash == std::string::npos ? key : key.substr(slash + 1);
}

}  // namespace

PartMeasurer::PartMeasurer(const PartLibrary& library, const StudPrimitives& primitives) : library_(library) {
  for (const std::string& name : primitives.studs) roles_.emplace(normalise_reference(name), StudRole::kStud);
  for (const std::string& name : primitives.anti_studs) roles_.emplace(normalise_reference(name), StudRole::kAntiStud);
}

std::string PartMeasurer::path_of(const std::string& key, const std::string& referrer, int line) const {
  std::string path = library_.find(key);
  if (path.empty()) {
    throw InputError(referrer.empty() ? library_.root() : referrer, line,
                     "'" + key + "' is not in the LDraw library at " + library_.root());
  }
  return path;
}

PartFile PartMeasurer::read(const std::string& key, const std::string& referrer, int line) const {
  const std::string path = path_of(key, referrer, line);
  return parse_part_file(io::read_input_file(path), path);
}

PartSummary PartMeasurer::summary(std::string_view part_name) const {
  return parse_summary(io::read_input_file(path_of(normalise_reference(part_name), "", 0)));
}

PartMeasurement PartMeasurer::measure(std::string_view part_name) {
  const std::string key = normalise_reference(part_name);
  const PartFile file = read(key, "", 0);
  PartMeasurement out;
  out.name = key;
  out.header = file.header;
  for (const SubfileRef& ref : file.subfiles) out.subfiles.push_back(normalise_reference(ref.name));
  const bool referenced_before = cache_.count(key) != 0;
  const Flat& flat = flatten(key, "", 0);
  for (const Vec3& p : flat.points) out.bbox.extend(p);
  out.studs = flat.studs;
  out.edges = flat.edges;
  // A part is seldom a subfile of another (an alias, a pattern's base): the cache keeps the
  // subparts and primitives that many share, not every part measured.
  if (!referenced_before) cache_.erase(key);
  return out;
}

const PartMeasurer::Flat& PartMeasurer::flatten(const std::string& key, const std::string& referrer, int line) {
  if (auto it = cache_.find(key); it != cache_.end()) return *it->second;
  if (!in_progress_.insert(key).second) {
    throw InputError(referrer, line, "'" + key + "' refers back to itself through its subfiles");
  }
  const std::string path = path_of(key, referrer, line);
  const PartFile file = parse_part_file(io::read_input_file(path), path);
  Flat flat;
  PointSet points;
  for (const Vec3& p : file.points) points.add(p);
  flat.edges = file.edges;
  for (const SubfileRef& ref : file.subfiles) {
    Flat sub;
    add_subfile(ref, path, sub);
    for (const Vec3& p : sub.points) points.add(p);
    flat.edges.insert(flat.edges.end(), sub.edges.begin(), sub.edges.end());
    for (StudPlacement& s : sub.studs) flat.studs.push_back(std::move(s));
  }
  flat.points = points.take();
  in_progress_.erase(key);
  return *cache_.emplace(key, std::make_unique<const Flat>(std::move(flat))).first->second;
}

// The subfile's points and stud placements, moved into this file's frame.
void PartMeasurer::add_subfile(const SubfileRef& ref, const std::string& source, Flat& into) {
  const std::string key = normalise_reference(ref.name);
  const Flat& sub = flatten(key, source, ref.line);
  const Transform& t = ref.transform;
  into.points.reserve(sub.points.size());
  for (const Vec3& p : sub.points) into.points.push_back(t.apply(p));
  into.edges.reserve(sub.edges.size());
  for (const Segment& e : sub.edges) into.edges.push_back({t.apply(e.a), t.apply(e.b)});
  if (auto role = roles_.find(file_name_of(key)); role != roles_.end()) {
    into.studs.push_back({file_name_of(key), role->second, t.t, unit(t.direction({0.0, -1.0, 0.0}))});
    return;  // a stud primitive's own parts are not more studs
  }
  for (const StudPlacement& s : sub.studs) {
    into.studs.push_back({s.primitive, s.role, t.apply(s.position), unit(t.direction(s.axis))});
  }
}

}  // namespace fabplan::ldraw
