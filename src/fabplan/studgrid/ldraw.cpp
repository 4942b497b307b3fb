#include "fabplan/studgrid/ldraw.hpp"

#include <utility>

#include "fabplan/studgrid/catalogue.hpp"

namespace fabplan::studgrid {
namespace {

LdrawReadOptions with_part_names(LdrawReadOptions options) {
  if (!options.is_part_name) {
    options.is_part_name = [](const std::string& name) {
      static const PartCatalogue catalogue = PartCatalogue::builtin();
      return catalogue.find(name) != nullptr || catalogue.known_title(name);
    };
  }
  return options;
}

}  // namespace

LdrawModel read_ldraw_file(const std::string& path, LdrawReadOptions options) {
  return ldraw::read_model_file(path, with_part_names(std::move(options)));
}

LdrawModel parse_ldraw(std::string_view text, const std::string& display_name, LdrawReadOptions options) {
  return ldraw::parse_model(text, display_name, with_part_names(std::move(options)));
}

}  // namespace fabplan::studgrid
