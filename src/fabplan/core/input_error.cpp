#include "fabplan/core/input_error.hpp"

#include <algorithm>

#include "fabplan/core/printable.hpp"

namespace fabplan {
namespace {

// The file name and the reason may carry text from the input (names, strings, lines): the
// message is printed to a terminal, so it is made printable; file() and reason() stay as given.
std::string format_one(const InputProblem& p) {
  std::string s = printable(p.file);
  if (p.line > 0) {
    s.append(":");
    s.append(std::to_string(p.line));
  }
  s.append(": ");
  s.append(printable(p.reason));
  return s;
}

}  // namespace

InputError::InputError(std::vector<InputProblem> problems, std::size_t total)
    : std::runtime_error(format(problems, total)),
      problems_(std::move(problems)),
      total_(std::max(total, problems_.size())) {
  if (problems_.empty()) problems_.push_back({"?", 0, "bad input"});
}

std::string InputError::format(const std::vector<InputProblem>& problems, std::size_t total) {
  if (problems.empty()) return "?: bad input";
  std::string s = format_one(problems.front());
  for (std::size_t k = 1; k < problems.size(); ++k) s += "\n  " + format_one(problems[k]);
  total = std::max(total, problems.size());
  if (total > problems.size()) {
    s += "\n  ... and " + std::to_string(total - problems.size()) + " more problem" +
         (total - problems.size() == 1 ? "" : "s") + " (" + std::to_string(total) + " in all)";
  } else if (total > 1) {
    s += "\n  (" + std::to_string(total) + " problems)";
  }
  return s;
}

std::uint64_t InputProblems::order_of(const std::string& file, int line) {
  const auto [it, inserted] = files_.try_emplace(file, static_cast<std::uint32_t>(files_.size()));
  // A problem of the file as a whole (line 0) comes after its lines' problems: those may be why.
  const std::uint32_t place = line > 0 ? static_cast<std::uint32_t>(line) : UINT32_MAX;
  return (static_cast<std::uint64_t>(it->second) << 32) | place;
}

void InputProblems::add(std::string file, int line, std::string reason) {
  const std::uint64_t order = order_of(file, line);
  // Problems of the file as a whole (line 0) are each counted; a line is named once.
  if (line > 0 && !lines_named_.insert(order).second) return;
  ++total_;
  Kept kept{order, {std::move(file), line, std::move(reason)}};
  if (kept_.size() < cap_) {
    kept_.push_back(std::move(kept));
    return;
  }
  const auto latest =
      std::max_element(kept_.begin(), kept_.end(), [](const Kept& a, const Kept& b) { return a.order < b.order; });
  if (order < latest->order) *latest = std::move(kept);
}

void InputProblems::add(const InputError& error) {
  for (const InputProblem& p : error.problems()) add(p.file, p.line, p.reason);
  total_ += error.total() - error.problems().size();
}

void InputProblems::throw_if_any() const {
  if (kept_.empty()) return;
  std::vector<Kept> sorted = kept_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Kept& a, const Kept& b) { return a.order < b.order; });
  std::vector<InputProblem> problems;
  problems.reserve(sorted.size());
  for (Kept& k : sorted) problems.push_back(std::move(k.problem));
  throw InputError(std::move(problems), total_);
}

void InputProblems::throw_with(std::string file, int line, std::string reason) {
  add(std::move(file), line, std::move(reason));
  throw_if_any();
  throw InputError("?", 0, "bad input");  // not reached: add() keeps at least one
}

}  // namespace fabplan
