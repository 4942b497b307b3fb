#include "fabplan/ldraw/library.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include "fabplan/core/input_error.hpp"

namespace fabplan::ldraw {
namespace {

namespace fs = std::filesystem;

// The library's folder with this name in any case ("parts", "PARTS"); empty when there is none.
fs::path child_folder(const fs::path& root, std::string_view name) {
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(root, ec)) {
    if (entry.is_directory(ec) && normalise_reference(entry.path().filename().string()) == name) return entry.path();
  }
  return {};
}

}  // namespace

std::string normalise_reference(std::string_view name) {
  while (!name.empty() && std::isspace(static_cast<unsigned char>(name.front()))) name.remove_prefix(1);
  while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.remove_suffix(1);
  std::string out(name);
  for (char& c : out) c = c == '\\' ? '/' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

PartLibrary::PartLibrary(const std::string& root) : root_(root) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw InputError(root, 0, "is not a folder (expected an LDraw library root)");
  const fs::path parts = child_folder(root, "parts");
  const fs::path primitives = child_folder(root, "p");
  if (parts.empty() || primitives.empty()) {
    throw InputError(root, 0, "is not an LDraw library: it has no parts/ and p/ folders");
  }
  index_folder(parts.string(), parts_);
  index_folder(primitives.string(), primitives_);
  for (const fs::directory_entry& entry : fs::directory_iterator(parts, ec)) {
    if (entry.is_regular_file(ec)) part_names_.push_back(normalise_reference(entry.path().filename().string()));
  }
  std::sort(part_names_.begin(), part_names_.end());
}

void PartLibrary::index_folder(const std::string& folder, std::unordered_map<std::string, std::string>& into) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const std::string relative = fs::relative(it->path(), folder, ec).generic_string();
    into.emplace(normalise_reference(relative), it->path().string());
  }
  if (ec) throw InputError(folder, 0, "cannot list the folder: " + ec.message());
}

std::string PartLibrary::find(std::string_view reference) const {
  const std::string key = normalise_reference(reference);
  if (auto it = parts_.find(key); it != parts_.end()) return it->second;
  if (auto it = primitives_.find(key); it != primitives_.end()) return it->second;
  return {};
}

}  // namespace fabplan::ldraw
