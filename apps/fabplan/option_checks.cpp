#include "option_checks.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <system_error>

namespace fabplan::app {
namespace {

// The digits of `text` as a whole number, if they are all digits and it fits.
bool read_whole(const std::string& text, std::uint64_t& value) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

const CLI::Validator kPositiveNumber(
    [](const std::string& text) {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      return end && *end == '\0' && v > 0 && std::isfinite(v) ? std::string()
                                                              : "must be a positive number, not '" + text + "'";
    },
    "POSITIVE");

const CLI::Validator kSeed(
    [](const std::string& text) {
      std::uint64_t value = 0;
      return read_whole(text, value) && value <= static_cast<std::uint64_t>(INT64_MAX)
                 ? std::string()
                 : "must be a non-negative integer below 2^63, not '" + text + "'";
    },
    "SEED");

CLI::Validator whole_number_up_to(std::uint64_t most) {
  return CLI::Validator(
      [most](const std::string& text) {
        std::uint64_t value = 0;
        return read_whole(text, value) && value >= 1 && value <= most
                   ? std::string()
                   : "must be a whole number from 1 to " + std::to_string(most) + ", not '" + text + "'";
      },
      "N");
}

void add_skip_parts_option(CLI::App& sub, std::vector<std::string>& skip_parts, bool from_plan) {
  const std::string what =
      "leave these parts out of the goal and the scene: 'unknown' (every part that is not a brick or plate on the "
      "stud grid) and/or part names, comma separated";
  sub.add_option("--skip-parts", skip_parts, from_plan ? what + "; default: as the plan records it" : what)
      ->delimiter(',');
}

}  // namespace fabplan::app
