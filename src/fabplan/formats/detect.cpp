#include "fabplan/formats/detect.hpp"

#include <nlohmann/json.hpp>

#include "fabplan/core/input_error.hpp"
#include "fabplan/formats/apex_mr.hpp"
#include "fabplan/formats/brickgpt.hpp"
#include "fabplan/io/json_input.hpp"

namespace fabplan::formats {
namespace {

std::string_view first_non_blank_line(std::string_view text) {
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    if (line.find_first_not_of(" \t\r") != std::string_view::npos) return line;
  }
  return {};
}

bool is_setup_key(const std::string& key) {
  const std::size_t dash = key.find('_');
  if (key.size() < 4 || key[0] != 'b' || dash == std::string::npos || dash == 1 || dash + 1 == key.size()) {
    return false;
  }
  for (std::size_t i = 1; i < dash; ++i) {
    if (key[i] < '0' || key[i] > '9') return false;
  }
  return true;  // after the '_' a number or a name ("b5_station1")
}

ModelFormat json_format(std::string_view text, const std::string& file) {
  const nlohmann::json doc = io::parse_json_text(text, file);
  if (doc.is_object() && !doc.empty()) {
    bool all_setup_keys = true;
    for (const auto& [key, value] : doc.items()) {
      if (value.is_object() && value.contains("brick_id")) return ModelFormat::kApexMrTask;
      all_setup_keys = all_setup_keys && is_setup_key(key);
    }
    if (all_setup_keys) return ModelFormat::kApexMrEnvSetup;
  }
  throw InputError(file, 1,
                   "a JSON file, but not a model fabplan reads: an APEX-MR assembly task has entries with brick_id, "
                   "an APEX-MR set-up has entries named b<brick_id>_<name>");
}

}  // namespace

std::string_view format_name(ModelFormat format) {
  switch (format) {
    case ModelFormat::kLdraw:
      return "LDraw";
    case ModelFormat::kApexMrTask:
      return "APEX-MR assembly task";
    case ModelFormat::kApexMrEnvSetup:
      return "APEX-MR environment set-up";
    case ModelFormat::kBrickGpt:
      return "BrickGPT text";
  }
  return "LDraw";
}

ModelFormat detect_model_format(std::string_view text, const std::string& file) {
  const std::string_view first = first_non_blank_line(text);
  const std::size_t start = first.find_first_not_of(" \t");
  if (start != std::string_view::npos && first[start] == '{') return json_format(text, file);
  if (is_brickgpt_line(first)) return ModelFormat::kBrickGpt;
  return ModelFormat::kLdraw;
}

std::optional<ConvertedModel> convert_to_ldraw(std::string_view text, const std::string& path) {
  const ModelFormat format = detect_model_format(text, path);
  switch (format) {
    case ModelFormat::kLdraw:
      return std::nullopt;
    case ModelFormat::kApexMrTask:
      return ConvertedModel{format, apex_task_ldraw(text, path)};
    case ModelFormat::kApexMrEnvSetup:
      return ConvertedModel{format, apex_env_setup_ldraw(text, path)};
    case ModelFormat::kBrickGpt:
      return ConvertedModel{format, brickgpt_ldraw(text, path)};
  }
  return std::nullopt;
}

}  // namespace fabplan::formats
