#pragma once
// LDraw models as the stud-grid domain reads them: the format's reader (ldraw/model_file.hpp),
// told by the built-in part tables which packed MPD blocks are parts by name (a DUPLO brick's
// file name, or a name the table knows by its title), unless the caller says otherwise.

#include <string>
#include <string_view>

#include "fabplan/ldraw/model_file.hpp"

namespace fabplan::studgrid {

using ldraw::kDefaultMaxParts;
using ldraw::LdrawModel;
using ldraw::LdrawPart;
using ldraw::LdrawReadOptions;
using ldraw::write_ldraw;

// ldraw::read_model_file and ldraw::parse_model, with options.is_part_name from the built-in
// table when the caller gives none. Throw InputError(path, line, reason) as those do.
[[nodiscard]] LdrawModel read_ldraw_file(const std::string& path, LdrawReadOptions options = {});
[[nodiscard]] LdrawModel parse_ldraw(std::string_view text, const std::string& display_name,
                                     LdrawReadOptions options = {});

}  // namespace fabplan::studgrid
