#pragma once
// Which format a model file is in, by its content (not its name), and the model as LDraw text
// whatever it came as, so every command reads APEX-MR and BrickGPT files where it reads LDraw.

#include <optional>
#include <string>
#include <string_view>

namespace fabplan::formats {

enum class ModelFormat { kLdraw, kApexMrTask, kApexMrEnvSetup, kBrickGpt };

// "LDraw", "APEX-MR assembly task", "APEX-MR environment set-up", "BrickGPT text".
[[nodiscard]] std::string_view format_name(ModelFormat format);

// A JSON object whose entries carry brick_id: an APEX-MR task; one whose keys are all
// b<brick_id>_<name>: an APEX-MR set-up; a first non-blank line "HxW (x,y,z)": BrickGPT; anything
// else is LDraw (its reader names what is wrong with it). A JSON object that is neither APEX-MR
// form, or text that is not JSON but starts with '{', is InputError.
[[nodiscard]] ModelFormat detect_model_format(std::string_view text, const std::string& file);

struct ConvertedModel {
  ModelFormat format = ModelFormat::kLdraw;
  std::string ldraw;
};

// The model read from `path` (its text given) as LDraw; none when it is LDraw already. Files
// beside it are read as the format needs them (an APEX-MR library and set-up).
[[nodiscard]] std::optional<ConvertedModel> convert_to_ldraw(std::string_view text, const std::string& path);

}  // namespace fabplan::formats
