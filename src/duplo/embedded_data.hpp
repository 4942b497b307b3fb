#pragma once
// Data tables compiled into the program (cmake/embed_text.cmake).

#include <string_view>

namespace fabplan::embedded {
std::string_view duplo_parts_tsv();
std::string_view ldraw_colours_tsv();
}  // namespace fabplan::embedded
