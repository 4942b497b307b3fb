#pragma once
// The pictures of the building instructions as shared SVG definitions, so the
// page grows linearly with the plan although every picture shows all that stands.
//
// - Cell drawings (style, colour, which edges are outlined) are defined once and
//   placed with <use>.
// - The plate and the goal's faint outlines are one backdrop under every picture;
//   a built brick covers its own outline, so the backdrop never changes.
// - The built bricks are a chain of patches: a patch is the bricks a step added
//   and the built cells in front of them, in painter's order, clipped to the new
//   bricks' region. Inside the clip it repaints everything that can be seen in
//   front of the older cells; outside it changes nothing. So the picture after a
//   step is the picture before with the patch on top, whatever the order of work.
// - Patches merge like a binary counter (two groups of 2^k patches make one of
//   2^(k+1)), so a picture names O(log n) groups and the page holds O(n) in all.
//   A merged group is an empty <g id="m7" data-of="m3 d6"/>: the page's script
//   expands a picture's layers into <use> elements of the drawn groups only when
//   the picture is on screen (or printed). Browsers copy the whole referenced tree
//   for every <use>, so live references in every picture would cost them
//   O(steps x bricks) again, though the file is linear.
// - Taking a built brick away cannot be painted over: the next picture starts a
//   new chain from a full drawing of what stands (rare: plans that move built bricks).

#include <cstdint>
#include <deque>
#include <iosfwd>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "fabplan/view/instructions.hpp"
#include "fabplan/view/iso_picture.hpp"

namespace fabplan::view {

struct FreshBrick {
  GridBox box;        // as it rests after the step
  bool stays = true;  // built from now on (in a goal pose), else drawn in this step's picture only
};

struct StepPicture {
  std::string layers;                  // ids of the groups to draw in order, in frame(); see below
  std::vector<std::uint32_t> handles;  // of the fresh bricks that stay, in order, for remove_built
};

class PictureChain {
 public:
  // `defs` receives the definitions as they are made, drawn on `grid`. `goal` are the backdrop's
  // outlines, `all` every box any picture shows (they size the plate and the frame).
  PictureChain(std::ostream& defs, const PictureGrid& grid, const std::vector<GridBox>& goal,
               const std::vector<GridBox>& all);

  // A brick built before the first step (the scene's bricks in goal poses).
  std::uint32_t add_built(const GridBox& box);
  void remove_built(std::uint32_t handle);

  // Defines the picture of a step that put down `fresh` (highlighted) and returns its id.
  StepPicture picture(const std::vector<FreshBrick>& fresh);

  [[nodiscard]] const iso::Extent& frame() const { return frame_; }

 private:
  struct Draw;
  void rebase();
  std::uint32_t stand(const GridBox& box);
  std::string use_cell(const GridBox& box, GridBox::Style style, int i, int j, int level);
  std::vector<Draw> built_in_front(const iso::Extent& clip, long long min_key) const;
  std::string draws_text(std::vector<Draw>& draws);
  void push_patch(const std::string& id);
  std::string new_id(char prefix);
  void occupy(std::uint32_t handle, bool on);

  std::ostream& defs_;
  PictureGrid grid_;
  iso::Extent frame_;
  std::map<std::string, std::string> symbols_;  // cell drawing key -> id
  std::deque<GridBox> bricks_;                  // by handle; a deque keeps Draw pointers valid
  std::vector<bool> standing_;
  std::unordered_map<long long, std::vector<std::uint32_t>> occupied_;  // built cells -> bricks
  int min_level_ = 0;
  int max_level_ = 0;
  int min_sum_ = 1 << 20;  // of i + j over the built cells
  int max_sum_ = -(1 << 20);
  std::string base_;                                 // full drawing the chain starts on ("" = none)
  std::vector<std::pair<std::string, int>> chunks_;  // merged patches: id, count
  bool stale_ = false;                               // a built brick went away since base_
  int next_id_ = 0;
};

}  // namespace fabplan::view
