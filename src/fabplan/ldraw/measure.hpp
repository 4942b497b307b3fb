#pragma once
// Measures LDraw parts: resolves their subfiles recursively with composed transforms (each file
// flattened once and cached) and reports the bounding box of the geometry, where the stud
// primitives sit, and the header. Knows the LDraw format only; which primitives are studs is
// the caller's choice (DUPLO and System use different ones).

#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "fabplan/ldraw/geometry.hpp"
#include "fabplan/ldraw/library.hpp"
#include "fabplan/ldraw/part_file.hpp"

namespace fabplan::ldraw {

enum class StudRole { kStud, kAntiStud };

// Primitive file names (normalised, "stud7.dat") that stand for a stud or an anti-stud (a tube
// or socket below). Their geometry counts for the box like any other; a stud primitive inside
// another is not counted twice.
struct StudPrimitives {
  std::vector<std::string> studs;
  std::vector<std::string> anti_studs;
};

struct StudPlacement {
  std::string primitive;  // "stud7.dat"
  StudRole role = StudRole::kStud;
  Vec3 position;  // the primitive's origin in the part
  Vec3 axis;      // where the primitive's local -Y (its "up") points in the part, unit length
};

struct PartMeasurement {
  std::string name;  // normalised, "3437.dat"
  PartHeader header;
  Box bbox;                    // of every geometry point, empty for a file without geometry
  std::vector<Segment> edges;  // every edge of the geometry, in the part's frame
  std::vector<StudPlacement> studs;
  std::vector<std::string> subfiles;  // the references written in the file itself, normalised
};

class PartMeasurer {
 public:
  PartMeasurer(const PartLibrary& library, const StudPrimitives& primitives);

  // Throws InputError when the part or one of its subfiles is missing, malformed or refers to itself.
  [[nodiscard]] PartMeasurement measure(std::string_view part_name);
  // The title and update alone, without parsing the geometry.
  [[nodiscard]] PartSummary summary(std::string_view part_name) const;

 private:
  struct Flat {
    std::vector<Vec3> points;  // distinct points
    std::vector<Segment> edges;
    std::vector<StudPlacement> studs;
  };

  [[nodiscard]] std::string path_of(const std::string& key, const std::string& referrer, int line) const;
  [[nodiscard]] PartFile read(const std::string& key, const std::string& referrer, int line) const;
  const Flat& flatten(const std::string& key, const std::string& referrer, int line);
  void add_subfile(const SubfileRef& ref, const std::string& source, Flat& into);

  const PartLibrary& library_;
  std::unordered_map<std::string, StudRole> roles_;
  std::unordered_map<std::string, std::unique_ptr<const Flat>> cache_;
  std::unordered_set<std::string> in_progress_;  // to name a file that refers back to itself
};

}  // namespace fabplan::ldraw
