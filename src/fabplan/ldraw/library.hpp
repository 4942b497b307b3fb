#pragma once
// An LDraw parts library on disk: its folders (parts/, parts/s/, p/, p/48/, ...) indexed once, so
// a reference such as "s\\3437s01.dat" or "48/4-4cyli.dat" finds its file in any spelling.

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace fabplan::ldraw {

// Lower case with '/' for '\\': "S\\3437S01.DAT" -> "s/3437s01.dat".
[[nodiscard]] std::string normalise_reference(std::string_view name);

class PartLibrary {
 public:
  // Indexes `root`; throws InputError(root, 0, reason) when it has no parts/ and p/ folder.
  explicit PartLibrary(const std::string& root);

  [[nodiscard]] const std::string& root() const { return root_; }
  // The path of the file a reference names, looked up as LDraw does: parts/ first, then p/;
  // empty when the library has no such file.
  [[nodiscard]] std::string find(std::string_view reference) const;
  // The files directly in parts/ (the parts, not their subparts), normalised names, sorted.
  [[nodiscard]] const std::vector<std::string>& part_names() const { return part_names_; }

 private:
  void index_folder(const std::string& folder, std::unordered_map<std::string, std::string>& into);

  std::string root_;
  std::unordered_map<std::string, std::string> parts_;       // "s/3437s01.dat" -> path under parts/
  std::unordered_map<std::string, std::string> primitives_;  // "48/4-4cyli.dat" -> path under p/
  std::vector<std::string> part_names_;
};

}  // namespace fabplan::ldraw
