// fabplan batch: many structures planned on all cores, each in a process of its own with its own
// time and memory limits, one JSON record per structure; a batch that stops resumes where it left
// off, and `--shard K/N` spreads one over machines (a Slurm array job, GNU parallel).

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "fabplan/core/input_error.hpp"
#include "fabplan/core/printable.hpp"
#include "fabplan/io/file_read.hpp"

namespace fabplan::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct BatchArgs {
  std::string input;
  std::vector<std::string> plan_options;  // after "--": given to every plan
  std::string jsonl;
  unsigned jobs = std::max(1U, std::thread::hardware_concurrency());
  std::string shard;  // "K/N"
  double time_limit_each = 60;
  double max_memory_each = 1024;
};

// One structure: the key its record carries, and the plan command's arguments for it.
struct Structure {
  std::string key;
  std::vector<std::string> plan_args;
};

bool model_file(const fs::path& p) {
  const std::string ext = p.extension().string();
  const std::string name = p.filename().string();
  if (name.ends_with("-scene.ldr") || name.ends_with("-scene.mpd")) return false;  // a goal's scene, found by name
  return ext == ".ldr" || ext == ".mpd" || ext == ".json" || ext == ".txt";
}

// A folder: each model file in it (sorted); a list: one structure a line, its model and plan
// options ("@house.ldr --scatter 7"), '#' comments and blank lines skipped.
std::vector<Structure> read_structures(const std::string& input) {
  std::vector<Structure> out;
  std::error_code ec;
  if (fs::is_directory(input, ec)) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(input, ec)) {
      if (entry.is_regular_file(ec) && model_file(entry.path())) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) out.push_back({f.string(), {f.string()}});
    if (out.empty()) throw InputError(input, 0, "the folder holds no model files (.ldr, .mpd, .json, .txt)");
    return out;
  }
  std::istringstream lines(io::read_input_file(input));
  int n = 0;
  for (std::string line; std::getline(lines, line);) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    Structure s;
    for (std::string w; words >> w;) s.plan_args.push_back(w);
    if (s.plan_args.empty() || s.plan_args.front().starts_with('#')) continue;
    if (s.plan_args.front().starts_with('-')) throw InputError(input, n, "a line starts with its model, not an option");
    for (const std::string& w : s.plan_args) s.key += (s.key.empty() ? "" : " ") + w;
    out.push_back(std::move(s));
  }
  if (out.empty()) throw InputError(input, 0, "the list names no structure");
  return out;
}

struct Shard {
  std::size_t k = 1, n = 1;
};

Shard parse_shard(const std::string& text) {
  Shard s;
  if (text.empty()) return s;
  const std::size_t slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    s.k = std::stoul(text.substr(0, slash));
    s.n = std::stoul(text.substr(slash + 1));
  } catch (const std::exception&) {
    throw InputError("--shard", 0, "must be K/N with whole numbers, not " + printable(text));
  }
  if (s.n == 0 || s.k == 0 || s.k > s.n) throw InputError("--shard", 0, "K/N needs 1 <= K <= N, not " + text);
  return s;
}

// The keys of the records already in `path`; a last line cut short (a batch stopped mid-write)
// is dropped from the file.
std::set<std::string> recorded_keys(const std::string& path) {
  std::set<std::string> keys;
  std::error_code ec;
  if (!fs::exists(path, ec)) return keys;
  const std::string text = io::read_input_file(path);
  const std::size_t complete = text.empty() ? 0 : text.rfind('\n') + 1;
  if (complete != text.size()) std::ofstream(path, std::ios::binary | std::ios::trunc) << text.substr(0, complete);
  std::istringstream lines(text.substr(0, complete));
  int n = 0;
  for (std::string line; std::getline(lines, line);) {
    ++n;
    const json rec = json::parse(line, nullptr, false);
    if (rec.is_discarded() || !rec.is_object() || !rec.contains("structure") || !rec["structure"].is_string()) {
      throw InputError(path, n, "not a record of fabplan batch (give another --jsonl, or remove the file)");
    }
    keys.insert(rec["structure"].get<std::string>());
  }
  return keys;
}

const char* status_of_exit(int code, bool killed) {
  if (killed) return "killed";
  switch (code) {
    case kExitSolved:
      return "solved";
    case kExitNoPlan:
      return "no_plan";
    case kExitLimit:
      return "limit_reached";
    case kExitBadInput:
      return "invalid_input";
    default:
      return "internal_error";
  }
}

// The run's first "fabplan: ..." message line, for a record's reason.
std::string first_message(const std::string& err_file) {
  std::ifstream in(err_file);
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("fabplan: error: ")) return printable(line.substr(16));
    if (line.starts_with("fabplan: ")) return printable(line.substr(9));
  }
  return "";
}

json record_of(const Structure& s, std::size_t index, const ChildEnd& end, double seconds, const fs::path& plan_file,
               const fs::path& err_file) {
  json rec = {{"structure", s.key},
              {"index", index},
              {"exit", end.exit_code},
              {"status", status_of_exit(end.exit_code, end.killed)},
              {"seconds", seconds}};
  std::error_code ec;
  if (fs::exists(plan_file, ec)) {
    const json plan = json::parse(io::read_input_file(plan_file.string()), nullptr, false);
    if (plan.is_object()) {
      int picks = 0;
      for (const json& step : plan.value("steps", json::array())) picks += step.value("action", "") == "pick";
      rec["status"] = plan.value("status", rec["status"].get<std::string>());
      rec["steps"] = plan.value("steps", json::array()).size();
      rec["picks"] = picks;
      if (plan.contains("stats") && plan["stats"].is_object()) rec["expanded"] = plan["stats"].value("expanded", 0);
      if (plan.contains("reason") && plan["reason"].is_string()) rec["reason"] = plan["reason"];
    }
  }
  if (!rec.contains("reason") && end.exit_code != kExitSolved) {
    rec["reason"] = end.killed ? "killed past its time limit" : first_message(err_file.string());
  }
  rec["buildable"] = rec["status"] == "solved";
  return rec;
}

int run_batch(const BatchArgs& a) {
  const Shard shard = parse_shard(a.shard);
  const std::vector<Structure> all = read_structures(a.input);
  const std::set<std::string> done = recorded_keys(a.jsonl);
  std::vector<std::size_t> todo;
  std::size_t in_shard = 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (k % shard.n != shard.k - 1) continue;
    ++in_shard;
    if (!done.contains(all[k].key)) todo.push_back(k);
  }
  std::ofstream out(a.jsonl, std::ios::app);
  if (!out) throw InputError(a.jsonl, 0, "cannot open the records file for writing");
  std::error_code ec;
  const fs::path work = fs::temp_directory_path(ec) / ("fabplan-batch-" + std::to_string(getpid()));
  fs::create_directories(work, ec);
  if (ec) throw InputError(work.string(), 0, "cannot make the batch's working folder: " + ec.message());

  block_child_signals();
  const auto started = std::chrono::steady_clock::now();
  std::map<pid_t, std::size_t> index_of;  // running child -> position in todo
  std::vector<ChildRun> running;
  std::map<std::string, int> count;
  std::size_t next = 0;
  const auto files = [&](std::size_t t) {
    const std::string stem = (work / std::to_string(t)).string();
    return std::array<std::string, 3>{stem + ".json", stem + ".out", stem + ".err"};
  };
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && running.size() < a.jobs) {
      const auto f = files(next);
      std::vector<std::string> args{"plan"};
      const Structure& s = all[todo[next]];
      args.insert(args.end(), s.plan_args.begin(), s.plan_args.end());
      args.insert(args.end(), a.plan_options.begin(), a.plan_options.end());
      args.insert(args.end(), {"-q", "--json", f[0], "--time-limit", std::to_string(a.time_limit_each), "--max-memory",
                               std::to_string(a.max_memory_each)});
      running.push_back(start_child(args, f[1], f[2]));
      index_of[running.back().pid] = next++;
    }
    const ChildEnd end = wait_for_a_child(running, a.time_limit_each + 10);
    const auto it = std::find_if(running.begin(), running.end(), [&](const ChildRun& r) { return r.pid == end.pid; });
    if (it == running.end()) continue;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->started).count();
    running.erase(it);
    const std::size_t t = index_of[end.pid];
    const auto f = files(t);
    const json rec = record_of(all[todo[t]], todo[t], end, seconds, f[0], f[2]);
    out << rec.dump() << "\n" << std::flush;
    ++count[rec["status"].get<std::string>()];
    for (const std::string& file : f) fs::remove(file, ec);
  }
  fs::remove_all(work, ec);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::cout << "fabplan batch: " << todo.size() << " structure(s) run, " << in_shard - todo.size()
            << " recorded before, of " << in_shard << " in shard " << shard.k << "/" << shard.n << " (" << all.size()
            << " in all), " << a.jobs << " at a time, " << wall << " s";
  for (const auto& [status, n] : count) std::cout << "; " << status << " " << n;
  std::cout << "\nRecords: " << a.jsonl << "\n";
  return kExitSolved;
}

}  // namespace

Command add_batch_command(CLI::App& app) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* sub = app.add_subcommand(
      "batch",
      "plan many structures, each in a process of its own with its own limits, on all cores; one JSON record "
      "per structure (resumable)");
  sub->add_option("input", args->input,
                  "a folder of models (.ldr, .mpd, APEX-MR .json, BrickGPT .txt), or a list file: one structure a "
                  "line, its model and plan options ('@house.ldr --scatter 7'), '#' comments")
      ->required();
  sub->add_option("plan_options", args->plan_options, "after '--': plan options for every structure (--feeders auto)");
  sub->add_option("--jsonl", args->jsonl, "the records file; structures it records already are skipped")->required();
  sub->add_option("-j,--jobs", args->jobs, "runs at a time (default: the machine's cores)")
      ->check(CLI::Range(1U, 256U));
  sub->add_option("--shard", args->shard,
                  "K/N: only the structures whose position in the input is K modulo N (1-based)");
  sub->add_option("--time-limit-each", args->time_limit_each, "seconds each structure may take (exit 11 past it)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--max-memory-each", args->max_memory_each, "MiB each structure may use (exit 11 past it)")
      ->check(CLI::PositiveNumber);
  return [args] { return run_batch(*args); };
}

}  // namespace fabplan::app
