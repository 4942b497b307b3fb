#pragma once
// The check the issue asks of every converted structure, on the typed brick list (the System
// planner does not exist yet): no two bricks share a stud cell on one level, every brick lies on
// the plate, and every brick reaches the plate through bricks whose footprints overlap one level
// apart (a brick on level 1 stands on the plate).

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "fabplan/formats/stud_structure.hpp"

namespace fabplan::formats::test {

struct CheckResult {
  std::vector<std::string> collisions;  // "note A / note B at cell (x, y) level L"
  std::vector<std::string> off_plate;   // notes
  std::vector<std::string> unreached;   // notes of bricks not connected to the plate
  [[nodiscard]] bool sound() const { return collisions.empty() && off_plate.empty() && unreached.empty(); }
};

inline CheckResult check_structure(const StudStructure& s) {
  CheckResult out;
  using Cell = std::tuple<int, int, int>;  // x, y, level
  std::map<Cell, std::size_t> owner;
  for (std::size_t i = 0; i < s.bricks.size(); ++i) {
    const StudBrick& b = s.bricks[i];
    if (b.x < 0 || b.y < 0 || b.x + b.size_x > s.plate_studs || b.y + b.size_y > s.plate_studs || b.level < 1) {
      out.off_plate.push_back(b.note);
    }
    for (int x = b.x; x < b.x + b.size_x; ++x) {
      for (int y = b.y; y < b.y + b.size_y; ++y) {
        const auto [it, fresh] = owner.emplace(Cell{x, y, b.level}, i);
        if (!fresh) {
          out.collisions.push_back(s.bricks[it->second].note + " / " + b.note + " at cell (" + std::to_string(x) +
                                   ", " + std::to_string(y) + ") level " + std::to_string(b.level));
        }
      }
    }
  }
  // Breadth first from the bricks on the plate, through shared cells one level up or down.
  std::vector<bool> reached(s.bricks.size(), false);
  std::vector<std::size_t> queue;
  for (std::size_t i = 0; i < s.bricks.size(); ++i) {
    if (s.bricks[i].level == 1) {
      reached[i] = true;
      queue.push_back(i);
    }
  }
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const StudBrick& b = s.bricks[queue[q]];
    for (const int level : {b.level - 1, b.level + 1}) {
      for (int x = b.x; x < b.x + b.size_x; ++x) {
        for (int y = b.y; y < b.y + b.size_y; ++y) {
          const auto it = owner.find(Cell{x, y, level});
          if (it != owner.end() && !reached[it->second]) {
            reached[it->second] = true;
            queue.push_back(it->second);
          }
        }
      }
    }
  }
  for (std::size_t i = 0; i < s.bricks.size(); ++i) {
    if (!reached[i]) out.unreached.push_back(s.bricks[i].note);
  }
  return out;
}

}  // namespace fabplan::formats::test
