#pragma once
// Bad input and configuration: thrown at set-up with the file, line and reason.
// Planning outcomes (no plan, limit reached) are values, never exceptions.
//
// One error may name several problems (every bad line of a file, up to a cap): InputProblems
// collects them as a reader goes on past a bad line, and throws them together.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace fabplan {

// One bad thing in the input. line 0 means "the file as a whole" (missing file, no base plate...).
struct InputProblem {
  std::string file;
  int line = 0;
  std::string reason;
};

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string reason)
      : InputError(std::vector<InputProblem>{{std::move(file), line, std::move(reason)}}, 1) {}
  // problems: the ones to name (not empty), in the order to name them; total: how many there
  // were in all (>= problems.size()), the rest counted in the message.
  InputError(std::vector<InputProblem> problems, std::size_t total);

  // The first problem.
  [[nodiscard]] const std::string& file() const { return problems_.front().file; }
  [[nodiscard]] int line() const { return problems_.front().line; }
  [[nodiscard]] const std::string& reason() const { return problems_.front().reason; }
  // Every problem named, and how many there were in all.
  [[nodiscard]] const std::vector<InputProblem>& problems() const { return problems_; }
  [[nodiscard]] std::size_t total() const { return total_; }

 private:
  // One line per problem ("file:line: reason"), the first as it always was; further problems on
  // lines of their own, indented, then the count. Each part is made printable.
  static std::string format(const std::vector<InputProblem>& problems, std::size_t total);

  std::vector<InputProblem> problems_;
  std::size_t total_ = 1;
};

// Collects the problems of one input (a file and its submodels), one per bad line, and names
// them in line order (a file's problems as a whole, line 0, after its lines'): the `cap` earliest, with a count of the
// rest. Each add is O(cap), and only the earliest `cap` problems are kept, so a file of a million bad lines costs no
// memory.
class InputProblems {
 public:
  static constexpr std::size_t kDefaultCap = 20;
  explicit InputProblems(std::size_t cap = kDefaultCap) : cap_(cap == 0 ? 1 : cap) {}

  // A second problem on a line already named is not counted again (a submodel used twice).
  void add(std::string file, int line, std::string reason);
  // Every problem of an error (another reader's, say).
  void add(const InputError& error);
  [[nodiscard]] bool empty() const { return total_ == 0; }
  [[nodiscard]] std::size_t count() const { return total_; }
  // Throws the problems as one InputError, if there are any.
  void throw_if_any() const;
  // Adds one more (a problem that stops the reading) and throws them all.
  [[noreturn]] void throw_with(std::string file, int line, std::string reason);

 private:
  struct Kept {
    std::uint64_t order = 0;  // file (by first appearance), then line
    InputProblem problem;
  };
  std::uint64_t order_of(const std::string& file, int line);

  std::size_t cap_;
  std::size_t total_ = 0;
  std::vector<Kept> kept_;                                // at most cap_, the earliest in order
  std::unordered_map<std::string, std::uint32_t> files_;  // file -> index by first appearance
  std::unordered_set<std::uint64_t> lines_named_;         // orders of the lines with a problem
};

}  // namespace fabplan
