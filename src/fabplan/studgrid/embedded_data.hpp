#pragma once
// Data tables compiled into the program (cmake/embed_text.cmake).

#include <string_view>

namespace fabplan::embedded {
std::string_view duplo_parts_tsv();
std::string_view system_parts_tsv();
std::string_view ldraw_colours_tsv();
std::string_view example_house_ldr();
std::string_view example_house_scene_ldr();
std::string_view example_diamond_ldr();
std::string_view example_diamond_scene_ldr();
}  // namespace fabplan::embedded
