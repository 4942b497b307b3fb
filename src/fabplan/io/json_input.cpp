#include "fabplan/io/json_input.hpp"

#include <algorithm>
#include <vector>

#include "fabplan/core/input_error.hpp"
#include "fabplan/io/file_read.hpp"

namespace fabplan::io {
namespace {

using json = nlohmann::json;

int line_of(std::string_view text, std::size_t offset) {
  const std::size_t end = std::min(offset, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
}

// Builds the document as nlohmann's own DOM parser does, with a depth cap, and keeps the path to
// the value being read ("steps[3].grip.x") for messages.
class CappedDomBuilder : public nlohmann::json_sax<json> {
 public:
  CappedDomBuilder(json& root, int max_depth) : root_(root), max_depth_(max_depth) {}

  bool null() override { return put(json(nullptr)); }
  bool boolean(bool v) override { return put(json(v)); }
  bool number_integer(number_integer_t v) override { return put(json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return put(json(v)); }
  bool number_float(number_float_t v, const string_t& /*text*/) override { return put(json(v)); }
  bool string(string_t& v) override { return put(json(std::move(v))); }
  bool binary(binary_t& v) override { return put(json::binary(std::move(v))); }
  bool start_object(std::size_t /*elements*/) override { return open(json::object()); }
  bool start_array(std::size_t /*elements*/) override { return open(json::array()); }
  bool key(string_t& k) override {
    frames_.back().key = std::move(k);
    return true;
  }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t position, const std::string& /*token*/, const nlohmann::detail::exception& e) override {
    error_position_ = position;
    error_ = e.id == 406 ? path() + ": the number is out of range (" + std::string(e.what()) + ")"
                         : std::string("not valid JSON: ") + e.what();
    return false;
  }

  [[nodiscard]] bool too_deep() const { return too_deep_; }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] std::size_t error_position() const { return error_position_; }

 private:
  struct Frame {
    json* value = nullptr;
    std::string key;        // the object's current key
    std::size_t index = 0;  // the array's element count so far
  };

  // Where the next value goes: the root, the open array's end, or the open object's current key.
  json* slot() {
    if (frames_.empty()) return &root_;
    Frame& f = frames_.back();
    if (f.value->is_array()) {
      ++f.index;
      f.value->push_back(json());
      return &f.value->back();
    }
    return &(*f.value)[f.key];
  }
  bool put(json&& v) {
    *slot() = std::move(v);
    return true;
  }
  bool open(json&& container) {
    if (static_cast<int>(frames_.size()) >= max_depth_) {
      too_deep_ = true;
      return false;
    }
    json* target = slot();
    *target = std::move(container);
    frames_.push_back(Frame{target, {}, 0});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }
  [[nodiscard]] std::string path() const {
    std::string out;
    for (const Frame& f : frames_) {
      // An outer array's last element is the open container; the innermost one's is still to come.
      const bool innermost = &f == &frames_.back();
      if (f.value->is_array()) {
        out += "[" + std::to_string(innermost ? f.index : f.index - 1) + "]";
      } else {
        out += (out.empty() ? "" : ".") + f.key;
      }
    }
    return out.empty() ? "the document" : out;
  }

  json& root_;
  int max_depth_;
  std::vector<Frame> frames_;
  bool too_deep_ = false;
  std::string error_;
  std::size_t error_position_ = 0;
};

}  // namespace

json parse_json_text(std::string_view text, const std::string& file, int max_depth) {
  json root;
  CappedDomBuilder builder(root, max_depth);
  const bool ok = json::sax_parse(text.begin(), text.end(), &builder);
  if (ok) return root;
  if (builder.too_deep()) {
    // The parser stopped at the bracket that went too deep: count lines up to the first one.
    std::size_t depth = 0;
    std::size_t offset = 0;
    bool in_string = false;
    for (; offset < text.size(); ++offset) {
      const char c = text[offset];
      if (in_string) {
        if (c == '\\') {
          ++offset;
        } else if (c == '"') {
          in_string = false;
        }
      } else if (c == '"') {
        in_string = true;
      } else if (c == '[' || c == '{') {
        if (++depth > static_cast<std::size_t>(max_depth)) break;
      } else if (c == ']' || c == '}') {
        --depth;
      }
    }
    throw InputError(file, line_of(text, offset),
                     "JSON nested deeper than " + std::to_string(max_depth) + " levels (no fabplan file needs that)");
  }
  // nlohmann's position is the count of characters read, one past the offending one.
  const std::size_t at = builder.error_position() > 0 ? builder.error_position() - 1 : 0;
  throw InputError(file, line_of(text, at), builder.error());
}

json read_json_file(const std::string& path, int max_depth) {
  return parse_json_text(read_input_file(path), path, max_depth);
}

}  // namespace fabplan::io
