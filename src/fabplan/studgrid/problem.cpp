#include "fabplan/studgrid/problem.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "fabplan/studgrid/colours.hpp"
#include "fabplan/studgrid/grip_rules.hpp"
#include "fabplan/studgrid/tool_poses.hpp"

namespace fabplan::studgrid {
namespace {

// Parts of the same name (an alias named as its target) and colour are interchangeable; a
// printed brick is not a plain one.
bool same_kind(const StudGridPart& part, const Brick& brick) {
  return part.colour == brick.colour && part.part == brick.part;
}

}  // namespace

std::vector<Feeder> feeders_for(const Layout& goal) {
  std::vector<Feeder> out;
  for (const Brick& b : goal.bricks) {
    const bool known =
        std::any_of(out.begin(), out.end(), [&](const Feeder& f) { return f.colour == b.colour && f.part == b.part; });
    if (known) continue;
    // "yellow-2x4"; a second shape of that name and colour (a 2x4 plate beside the 2x4 brick)
    // keeps its kind, "white-2x4-plate", and then its part, so no two feeders share a name.
    std::string full = colour_name(b.colour) + "-" + describe_shape(*b.shape);
    std::replace(full.begin(), full.end(), ' ', '-');
    const auto taken = [&](const std::string& n) {
      return std::any_of(out.begin(), out.end(), [&](const Feeder& f) { return f.name == n; });
    };
    std::string name = full.substr(0, full.rfind('-'));  // drop "-brick" / "-plate"
    if (taken(name)) name = full;
    if (taken(name)) name = full + "-" + b.part.substr(0, b.part.rfind('.'));
    out.push_back(Feeder{name, b.shape, b.part, b.colour, std::nullopt});
  }
  return out;
}

std::string describe_part(const StudGridParts& parts, PartIndex p) {
  const StudGridPart& part = parts.parts[static_cast<std::size_t>(p)];
  return colour_name(part.colour) + " " + describe_shape(*part.shape) + " (scene line " + std::to_string(part.line) +
         ")";
}

StudGridProblem::StudGridProblem(const Layout& goal, const Layout& scene, StudGridOptions options)
    : options_(std::move(options)) {
  assign_parts(goal, scene);
  // The fingers work on the plate's grid: their span and housing are counted in its cells.
  if (parts_.plate.shape != nullptr) options_.fingers.family = parts_.plate.shape->family;
  context_.parts = &parts_;
  context_.table = &table_;
  context_.types = StudGridAttributeTypes::register_in(table_);
  context_.manipulators = &options_.cell;
  context_.fingers = options_.fingers;
  context_.hints = options_.skill_hints;
  context_.multi_grasp = options_.multi_grasp;
  context_.aside_places = options_.skill_hints ? 1 : 2;  // with hints: the best place only

  analyzer_ = std::make_unique<BrickAnalyzer>(context_);
  std::vector<AttributeId> ids;
  analyzer_->analyze(StudGridConstructionPlan(parts_, StudGridConstructionPlan::Poses::kGoal), table_, ids);
  problem_.goal = Situation(ids, table_);
  ids.clear();
  analyzer_->analyze(StudGridConstructionPlan(parts_, StudGridConstructionPlan::Poses::kScene), table_, ids);
  problem_.initial = Situation(ids, table_);
  find_goal_supports();

  world_ = std::make_unique<StudGridWorld>(parts_, table_, context_.types, problem_.goal);
  context_.world = world_.get();
  order_check_ = std::make_unique<AssemblyOrderCheck>(parts_, options_.fingers);
  set_aside_ = std::make_unique<SetAside>(parts_, options_.fingers);
  // The paper's place skill knows no places aside. Without hints they are
  // offered only where its scenes end: parts that lie in the goal's way or on
  // each other, and sub-assemblies to be built aside (multi grasp).
  bool use_set_aside = options_.set_aside;
  if (use_set_aside && !options_.skill_hints && !options_.multi_grasp) {
    world_->load(problem_.initial);
    use_set_aside = false;
    for (PartIndex p = 1; p < static_cast<PartIndex>(parts_.parts.size()) && !use_set_aside; ++p) {
      const bool on_another = world_->state(p) == PartState::kStanding && world_->pose(p).level > 0;
      use_set_aside = on_another || set_aside_->maybe_in_the_way(*world_, p);
    }
  }
  context_.set_aside = use_set_aside ? set_aside_.get() : nullptr;
  deadlock_ = std::make_unique<DeadlockPredictor>(context_, *order_check_);
  pickup_ = std::make_unique<PickupSkill>(context_, options_.deadlock_veto ? deadlock_.get() : nullptr);
  place_ = std::make_unique<PlaceSkill>(context_);
  if (options_.robot_cell) {
    const Eigen::Isometry3d plate = plate_frame_pose(parts_.plate.position, parts_.plate.matrix);
    reach_ = std::make_unique<cell::Reachability>(*options_.robot_cell, options_.robot_cell->plate * plate.inverse());
    geometry_ = std::make_unique<StudGridActionGeometry>(context_, tool_contact(options_.robot_cell->grippers.front()));
  }
  manipulators_ = std::make_unique<cell::RobotGripperModule>(options_.cell, reach_.get(), geometry_.get());

  problem_.attributes = &table_;
  problem_.part_count = parts_.parts.size();
  problem_.manipulators = options_.cell;
  problem_.model = world_.get();
  problem_.skills = {pickup_.get(), place_.get()};
  problem_.manipulator_module = manipulators_.get();
  problem_.filters = {deadlock_.get()};
  check_feasibility();
}

void StudGridProblem::assign_parts(const Layout& goal, const Layout& scene) {
  parts_.plate = scene.plate;
  parts_.goal_bricks = goal.bricks;
  StudGridPart plate;
  plate.shape = scene.plate.shape;
  plate.id = scene.plate.id;
  plate.line = scene.plate.line;
  parts_.parts.push_back(plate);
  for (const Brick& b : scene.bricks) {
    StudGridPart part;
    part.shape = b.shape;
    part.part = b.part;
    part.colour = b.colour;
    part.id = b.id;
    part.line = b.line;
    part.scene_pose = b.pose;
    parts_.parts.push_back(part);
  }

  // The k-th goal brick of a shape and colour takes the k-th such scene part,
  // except that a scene part already standing exactly where a goal brick of
  // its kind goes fills that one.
  parts_.slot_part.assign(goal.bricks.size(), -1);
  for (std::size_t s = 0; s < goal.bricks.size(); ++s) {
    const Brick& g = goal.bricks[s];
    const Box gb = box_of(*g.shape, g.pose);
    for (PartIndex p = 1; p < static_cast<PartIndex>(parts_.parts.size()); ++p) {
      StudGridPart& part = parts_.parts[p];
      if (part.goal_slot >= 0 || !same_kind(part, g)) continue;
      const Box pb = box_of(*part.shape, part.scene_pose);
      if (pb.i == gb.i && pb.j == gb.j && pb.level == gb.level && pb.ex == gb.ex && pb.ez == gb.ez) {
        part.goal_slot = static_cast<int>(s);
        parts_.slot_part[s] = p;
        break;
      }
    }
  }
  std::map<std::string, int> missing;
  parts_.feeders = options_.feeders;
  parts_.feeder_parts.assign(parts_.feeders.size(), {});
  std::vector<int> used(parts_.feeders.size(), 0);
  for (std::size_t s = 0; s < goal.bricks.size(); ++s) {
    if (parts_.slot_part[s] >= 0) continue;
    const Brick& g = goal.bricks[s];
    for (PartIndex p = 1; p < static_cast<PartIndex>(parts_.parts.size()); ++p) {
      StudGridPart& part = parts_.parts[p];
      if (part.goal_slot >= 0 || !same_kind(part, g)) continue;
      part.goal_slot = static_cast<int>(s);
      parts_.slot_part[s] = p;
      break;
    }
  }
  // A feeder hands out its parts in order, each to its own slot: lowest slots first, so that
  // the order it imposes builds from the bottom up.
  std::vector<std::size_t> by_level(goal.bricks.size());
  for (std::size_t s = 0; s < by_level.size(); ++s) by_level[s] = s;
  std::stable_sort(by_level.begin(), by_level.end(),
                   [&](std::size_t a, std::size_t b) { return goal.bricks[a].pose.level < goal.bricks[b].pose.level; });
  for (std::size_t s : by_level) {
    if (parts_.slot_part[s] < 0 && !take_from_feeder(s, used)) {
      const Brick& g = goal.bricks[s];
      ++missing[colour_name(g.colour) + " " + describe_shape(*g.shape)];
    }
  }
  for (std::size_t s = 0; s < goal.bricks.size(); ++s) {
    const PartIndex p = parts_.slot_part[s];
    if (p >= 0) parts_.parts[p].goal_pose = goal.bricks[s].pose;
  }
  if (!missing.empty()) {
    std::ostringstream why;
    why << "the scene lacks parts the goal needs:";
    bool first = true;
    for (const auto& [what, count] : missing) {
      why << (first ? " " : ", ") << count << " x " << what;
      first = false;
    }
    infeasible_ = why.str();
  }
}

bool StudGridProblem::take_from_feeder(std::size_t slot, std::vector<int>& used) {
  const Brick& g = parts_.goal_bricks[slot];
  // Of the feeders with this part, the one that has handed out the fewest: feeders of the same
  // part (one beside each robot, say) take turns.
  std::optional<std::size_t> chosen;
  for (std::size_t f = 0; f < parts_.feeders.size(); ++f) {
    const Feeder& feeder = parts_.feeders[f];
    if (feeder.colour != g.colour || feeder.part != g.part) continue;
    if (feeder.count && used[f] >= *feeder.count) continue;
    if (!chosen || used[f] < used[*chosen]) chosen = f;
  }
  if (chosen) {
    const std::size_t f = *chosen;
    const Feeder& feeder = parts_.feeders[f];
    ++used[f];
    StudGridPart part;
    part.shape = feeder.shape;
    part.part = feeder.part;
    part.colour = feeder.colour;
    part.feeder = static_cast<int>(f);
    part.goal_slot = static_cast<int>(slot);
    parts_.slot_part[slot] = static_cast<PartIndex>(parts_.parts.size());
    parts_.feeder_parts[f].push_back(parts_.slot_part[slot]);
    parts_.parts.push_back(part);
    return true;
  }
  return false;
}

void StudGridProblem::find_goal_supports() {
  context_.goal_supports.assign(parts_.parts.size(), {});
  for (AttributeId id : problem_.goal.ids()) {
    const AttributeKey& k = table_.key(id);
    if (k.type != context_.types.placement) continue;
    context_.goal_supports[static_cast<std::size_t>(k.part_a)].push_back(
        GoalSupport{k.part_b, k.data[0], k.data[1], k.data[2], k.data[3]});
  }
}

// The goal bricks that must be moved (not already standing in their goal pose) and that the
// jaws cannot span along either axis: no order of steps helps them, so say why before searching.
std::optional<std::string> StudGridProblem::ungrippable_parts() const {
  const FingerGeometry& fingers = options_.fingers;
  std::ostringstream why;
  int count = 0;
  for (PartIndex p = 1; p < static_cast<PartIndex>(parts_.parts.size()); ++p) {
    const StudGridPart& part = parts_.parts[p];
    if (part.goal_slot < 0 || (part.feeder < 0 && part.goal_pose && part.scene_pose == *part.goal_pose)) continue;
    const PartShape& shape = *part.shape;
    if (fingers.can_span(shape.studs_x) || fingers.can_span(shape.studs_z)) continue;
    const Brick& g = parts_.goal_bricks[static_cast<std::size_t>(part.goal_slot)];
    const double narrow_mm = std::min(shape.studs_x, shape.studs_z) * shape.family->pitch_ldu * kMillimetresPerLdu;
    why << (count++ == 0 ? "" : "; ") << "goal line " << g.line << " (" << colour_name(g.colour) << " "
        << describe_shape(shape) << ") is " << narrow_mm << " mm across its narrow side";
  }
  if (count == 0) return std::nullopt;
  std::ostringstream text;
  text << "no gripper of the cell can hold " << (count == 1 ? "a part" : std::to_string(count) + " parts")
       << " the goal needs: the jaws open at most " << fingers.max_opening_mm << " mm, and " << why.str();
  return text.str();
}

std::string StudGridProblem::goal_part_words(PartIndex p) const {
  const Brick& g = parts_.goal_bricks[static_cast<std::size_t>(parts_.parts[p].goal_slot)];
  return "goal line " + std::to_string(g.line) + " (" + colour_name(g.colour) + " " + describe_shape(*g.shape) +
         ", level " + std::to_string(g.pose.level) + ")";
}

bool StudGridProblem::goal_cell_supported(PartIndex p, int i, int j) const {
  const Box box = parts_.goal_box(p);
  if (box.level == 0) return parts_.plate.has_stud(i, j);
  for (PartIndex q = 1; q < static_cast<PartIndex>(parts_.parts.size()); ++q) {
    if (q == p || parts_.parts[q].goal_slot < 0) continue;
    const Box b = parts_.goal_box(q);
    if (b.top() == box.level && i >= b.i && i < b.i + b.ex && j >= b.j && j < b.j + b.ez) return true;
  }
  return false;
}

// Goal parts with nothing under them, held only by what stands on them: every tool here puts a
// part down from above onto what it plugs into, so no order of steps places them.
std::optional<std::string> StudGridProblem::hanging_parts() const {
  std::string list;
  int count = 0;
  for (PartIndex p = 1; p < static_cast<PartIndex>(parts_.parts.size()); ++p) {
    if (parts_.parts[p].goal_slot < 0) continue;
    const Box box = parts_.goal_box(p);
    bool under = false;
    for (int j = box.j; j < box.j + box.ez && !under; ++j) {
      for (int i = box.i; i < box.i + box.ex && !under; ++i) under = goal_cell_supported(p, i, j);
    }
    if (under) continue;
    list += (count++ == 0 ? "" : "; ") + goal_part_words(p);
  }
  if (count == 0) return std::nullopt;
  return std::to_string(count) +
         " goal part(s) hang from the parts above them, with nothing below to be put down on (" +
         "the robots place parts from above; a part pushed up from below, as APEX-MR's handover does, is not " +
         "planned): " + list;
}

// The top tool presses a strip of studs along an edge of a part's top; where no such strip has a
// stud over support in the goal, pressing would bend the part off its connection.
std::optional<std::string> StudGridProblem::unpressable_parts() const {
  const FingerGeometry& tool = options_.fingers;
  if (!tool.top_press()) return std::nullopt;
  std::string list;
  int count = 0;
  for (PartIndex p = 1; p < static_cast<PartIndex>(parts_.parts.size()); ++p) {
    const StudGridPart& part = parts_.parts[p];
    if (part.goal_slot < 0 || (part.feeder < 0 && part.goal_pose && part.scene_pose == *part.goal_pose)) continue;
    const Box box = parts_.goal_box(p);
    bool pressable = false;
    for (int axis = 0; axis < 2 && !pressable; ++axis) {
      pressable = best_press_strip(
                      tool, box, axis, [&](int i, int j) { return goal_cell_supported(p, i, j); },
                      [](PressStrip) { return true; })
                      .has_value();
    }
    if (!pressable) list += (count++ == 0 ? "" : "; ") + goal_part_words(p);
  }
  if (count == 0) return std::nullopt;
  return "the top tool presses a strip of " + std::to_string(tool.band_cells) +
         " studs along an edge of a part's top, and for " + std::to_string(count) +
         " goal part(s) no edge has a stud over support (pressing would bend them off; a second robot holding "
         "the structure from below there, as APEX-MR's support does, is not planned): " +
         list;
}

void StudGridProblem::check_feasibility() {
  if (infeasible_) return;
  infeasible_ = ungrippable_parts();
  // Multi grasp may build a hanging part aside on what holds it and bring them in together.
  if (!infeasible_ && !options_.multi_grasp) infeasible_ = hanging_parts();
  if (!infeasible_) infeasible_ = unpressable_parts();
  if (infeasible_) return;
  const std::vector<char> nothing_built(parts_.parts.size(), 0);
  const std::vector<PartIndex> stuck = order_check_->stuck_parts(nothing_built);
  if (stuck.empty()) return;
  std::ostringstream why;
  why << "no order of single-part insertions builds the goal: ";
  why << stuck.size() << " goal brick(s) can never go in, because whichever of them goes in last finds "
      << (options_.fingers.top_press()
              ? "something on top of it:"
              : "something on top of it or no free strip beside it for the gripper's fingers:");
  std::vector<PartIndex> sorted = stuck;
  std::sort(sorted.begin(), sorted.end(), [&](PartIndex a, PartIndex b) {
    return parts_.goal_bricks[parts_.parts[a].goal_slot].line < parts_.goal_bricks[parts_.parts[b].goal_slot].line;
  });
  for (PartIndex p : sorted) why << " " << goal_part_words(p) << ";";
  std::string text = why.str();
  text.pop_back();
  infeasible_ = text;
}

}  // namespace fabplan::studgrid
