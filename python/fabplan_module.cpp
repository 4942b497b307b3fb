// fabplan._fabplan: the Python module's C++ side (python/fabplan/__init__.py is its face). Plans,
// validates and simulates through fabplan::api, the calls the fabplan program's commands make,
// with the GIL released while C++ works; results are plain Python data (the plan file's document
// as dicts), bad input raises fabplan.InputError with the file, line and reason.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fabplan/api/plan_files.hpp"
#include "fabplan/api/planner.hpp"
#include "fabplan/core/input_error.hpp"
#include "fabplan/core/version.hpp"
#include "fabplan/plan/plan_reader.hpp"
#include "fabplan/plan/plan_writer.hpp"
#include "fabplan/search/statistics.hpp"

namespace py = pybind11;

namespace {

// JSON as Python's own types (dict, list, str, int, float, bool, None).
py::object to_python(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [key, item] : value.items()) out[py::str(key)] = to_python(item);
      return out;
    }
    case nlohmann::json::value_t::array: {
      py::list out(value.size());
      for (std::size_t i = 0; i < value.size(); ++i) out[i] = to_python(value[i]);
      return out;
    }
    case nlohmann::json::value_t::string:
      return py::str(value.get_ref<const std::string&>());
    case nlohmann::json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(value.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(value.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(value.get<double>());
    default:
      return py::none();
  }
}

struct PlanArguments {
  std::string goal;
  std::optional<std::string> goal_text;
  std::optional<std::string> scene;
  std::optional<std::uint64_t> scatter;
  std::string config;
  int robots = 1;
  std::string cell;
  std::string grasp;
  std::string feeders;
  bool deadlock_prediction = true;
  bool bottom_up = true;
  std::uint64_t max_states = 0;
  double time_limit_s = 0;
  std::vector<std::string> skip_parts;
  std::optional<std::array<int, 2>> at;
  std::optional<std::string> parts;
};

fabplan::api::PlanRequest plan_request(const PlanArguments& a) {
  fabplan::api::PlanRequest request;
  request.input.goal = a.goal;
  request.input.goal_text = a.goal_text;
  request.input.scene = a.scene;
  request.input.scatter_seed = a.scatter;
  request.input.skip_parts = a.skip_parts;
  request.input.at = a.at;
  request.input.parts_file = a.parts;
  request.config = a.config;
  request.robots = a.robots;
  request.cell_file = a.cell;
  request.grasp = a.grasp;
  request.feeders = a.feeders;
  request.deadlock_prediction = a.deadlock_prediction;
  request.bottom_up = a.bottom_up;
  if (a.max_states > 0) request.limits.max_states = a.max_states;
  if (a.time_limit_s > 0) request.limits.time_limit_s = a.time_limit_s;
  return request;
}

// What a plan call gives back, before it becomes Python data (made with the GIL released).
struct PlanOutcome {
  nlohmann::json document;
  fabplan::search::SearchStatistics stats;
  std::string status;
  std::string reason;
  std::size_t steps = 0;
  std::size_t picks = 0;
  double total_ms = 0;
  double parse_ms = 0;
};

PlanOutcome plan_outcome(const PlanArguments& arguments) {
  const fabplan::api::PlanRequest request = plan_request(arguments);
  const std::unique_ptr<fabplan::api::PlannedModel> planned = fabplan::api::plan_model(request);
  const fabplan::studgrid::StudGridPlan& plan = planned->plan();
  PlanOutcome out;
  out.document = fabplan::plan::write_plan(fabplan::api::plan_document(*planned, request, arguments.goal));
  out.stats = plan.stats;
  out.status = fabplan::search::to_string(plan.status);
  out.reason = plan.reason;
  out.steps = plan.steps.size();
  for (const fabplan::studgrid::StudGridStep& s : plan.steps) out.picks += s.kind == fabplan::studgrid::kActionPick;
  out.total_ms = plan.total_ms;
  out.parse_ms = planned->inputs.parse_ms;
  return out;
}

py::dict statistics(const PlanOutcome& o) {
  py::dict out;
  out["expanded"] = o.stats.expanded;
  out["generated"] = o.stats.generated;
  out["pruned"] = o.stats.pruned;
  out["duplicates"] = o.stats.duplicates;
  out["reopened"] = o.stats.reopened;
  out["peak_memory_bytes"] = o.stats.peak_memory_bytes;
  out["search_ms"] = o.stats.search_ms;
  out["planning_ms"] = o.total_ms;
  out["parse_ms"] = o.parse_ms;
  return out;
}

py::dict plan(const PlanArguments& arguments) {
  PlanOutcome outcome;
  {
    const py::gil_scoped_release release;
    outcome = plan_outcome(arguments);
  }
  py::dict out;
  out["status"] = outcome.status;
  out["buildable"] = outcome.status == "solved";
  out["reason"] = outcome.reason;
  out["steps"] = outcome.steps;
  out["picks"] = outcome.picks;
  out["statistics"] = statistics(outcome);
  out["plan"] = to_python(outcome.document);
  return out;
}

fabplan::plan::PlanDocument read_plan_text(const std::string& text, const std::string& name) {
  const nlohmann::json parsed = nlohmann::json::parse(text, nullptr, false);
  if (parsed.is_discarded()) throw fabplan::InputError(name, 0, "not a JSON document");
  return fabplan::plan::read_plan(parsed, name);
}

py::dict validate(const std::string& plan_text, const std::string& plan_name, const std::string& goal,
                  const std::optional<std::string>& scene, bool single_grasp) {
  fabplan::plan::CheckResult result;
  {
    const py::gil_scoped_release release;
    fabplan::api::ValidateRequest request;
    request.goal = goal;
    request.scene = scene;
    request.single_grasp = single_grasp;
    result = fabplan::api::validate_plan(read_plan_text(plan_text, plan_name), plan_name, request);
  }
  py::dict out;
  out["valid"] = result.valid;
  out["step"] = result.step;
  out["message"] = result.message;
  return out;
}

py::dict simulate(const std::string& plan_text, const std::string& plan_name, const std::string& cell, int robots) {
  nlohmann::json timeline;
  double cycle = 0;
  double sequential = 0;
  std::vector<std::pair<int, std::string>> issues;
  {
    const py::gil_scoped_release release;
    fabplan::api::SimulateRequest request;
    request.cell_file = cell;
    request.robots = robots;
    const fabplan::api::SimulatedPlan simulated =
        fabplan::api::simulate_plan(read_plan_text(plan_text, plan_name), plan_name, request);
    const fabplan::exec::Execution& e = simulated.simulation.execution;
    cycle = e.cycle_time;
    sequential = e.sequential_time;
    for (const fabplan::exec::Issue& i : e.issues) issues.emplace_back(i.step, i.what);
    timeline = fabplan::sim::timeline_to_json(simulated.simulation, simulated.cell, plan_name, simulated.cell_file);
  }
  py::dict out;
  out["cycle_time_s"] = cycle;
  out["sequential_time_s"] = sequential;
  py::list issue_list;
  for (const auto& [step, what] : issues) {
    py::dict issue;
    issue["step"] = step;
    issue["what"] = what;
    issue_list.append(issue);
  }
  out["issues"] = issue_list;
  out["timeline"] = to_python(timeline);
  return out;
}

}  // namespace

PYBIND11_MODULE(_fabplan, m) {
  m.doc() = "fabplan's C++ side; use the fabplan package";
  m.attr("__version__") = fabplan::kVersion;
  // fabplan.InputError(ValueError): .file, .line, .reason of the first problem, .problems all of them.
  static py::exception<fabplan::InputError> input_error(m, "InputError", PyExc_ValueError);
  // pybind11 takes a translator as void(*)(std::exception_ptr): the pointer by value.
  py::register_exception_translator([](std::exception_ptr thrown) {  // NOLINT(performance-unnecessary-value-param)
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const fabplan::InputError& e) {
      // The class called as Python would call it; py::exception's own call only sets the error.
      py::object error = py::reinterpret_borrow<py::object>(input_error)(e.what());
      error.attr("file") = e.file();
      error.attr("line") = e.line();
      error.attr("reason") = e.reason();
      py::list problems;
      for (const fabplan::InputProblem& p : e.problems()) problems.append(py::make_tuple(p.file, p.line, p.reason));
      error.attr("problems") = problems;
      error.attr("total") = e.total();
      PyErr_SetObject(input_error.ptr(), error.ptr());
    }
  });
  py::class_<PlanArguments>(m, "PlanArguments")
      .def(py::init<>())
      .def_readwrite("goal", &PlanArguments::goal)
      .def_readwrite("goal_text", &PlanArguments::goal_text)
      .def_readwrite("scene", &PlanArguments::scene)
      .def_readwrite("scatter", &PlanArguments::scatter)
      .def_readwrite("config", &PlanArguments::config)
      .def_readwrite("robots", &PlanArguments::robots)
      .def_readwrite("cell", &PlanArguments::cell)
      .def_readwrite("grasp", &PlanArguments::grasp)
      .def_readwrite("feeders", &PlanArguments::feeders)
      .def_readwrite("deadlock_prediction", &PlanArguments::deadlock_prediction)
      .def_readwrite("bottom_up", &PlanArguments::bottom_up)
      .def_readwrite("max_states", &PlanArguments::max_states)
      .def_readwrite("time_limit_s", &PlanArguments::time_limit_s)
      .def_readwrite("skip_parts", &PlanArguments::skip_parts)
      .def_readwrite("at", &PlanArguments::at)
      .def_readwrite("parts", &PlanArguments::parts);
  m.def("plan", &plan, py::arg("arguments"));
  m.def("validate", &validate, py::arg("plan_text"), py::arg("plan_name"), py::arg("goal"), py::arg("scene"),
        py::arg("single_grasp"));
  m.def("simulate", &simulate, py::arg("plan_text"), py::arg("plan_name"), py::arg("cell"), py::arg("robots"));
}
