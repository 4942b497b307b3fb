#include "shelf_arguments.hpp"

#include <charconv>
#include <system_error>

namespace shelf {
namespace {

// A whole decimal number in [low, high], else false: "3x" or "+3" or "99999999999" are refused.
bool parse_count(std::string_view text, int low, int high, int& out) {
  if (text.empty()) return false;
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size()) return false;
  if (value < low || value > high) return false;
  out = value;
  return true;
}

// The argument as it may be printed: control bytes and non-ASCII as \xNN, so a stray escape
// sequence on the command line cannot garble the terminal the error goes to.
std::string shown(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xf];
    }
  }
  return out;
}

}  // namespace

std::string usage() {
  return "usage: shelf_planner [COLUMNS | COLUMNSxROWS]\n"
         "  plans filling a shelf of COLUMNS (1.." +
         std::to_string(kMaxColumns) + ", default 3) columns of ROWS (1.." + std::to_string(kMaxRows) +
         ", default 2) slots, one behind the other, with boxes from a table\n";
}

Arguments parse_arguments(const std::vector<std::string_view>& args) {
  Arguments out;
  if (args.empty()) return out;
  if (args.size() > 1) {
    out.error = "expected at most one argument, got " + std::to_string(args.size());
    return out;
  }
  const std::string_view arg = args.front();
  if (arg == "-h" || arg == "--help") {
    out.help = true;
    return out;
  }
  const std::size_t x = arg.find('x');
  const std::string_view columns = arg.substr(0, x);
  const std::string_view rows = x == std::string_view::npos ? std::string_view{} : arg.substr(x + 1);
  ShelfSize size;
  if (!parse_count(columns, 1, kMaxColumns, size.columns)) {
    out.error =
        "bad shelf size '" + shown(arg) + "': COLUMNS must be a whole number from 1 to " + std::to_string(kMaxColumns);
    return out;
  }
  if (x != std::string_view::npos && !parse_count(rows, 1, kMaxRows, size.rows)) {
    out.error =
        "bad shelf size '" + shown(arg) + "': ROWS must be a whole number from 1 to " + std::to_string(kMaxRows);
    return out;
  }
  out.size = size;
  return out;
}

}  // namespace shelf
