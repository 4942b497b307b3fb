#include "fabplan/view/picture_chain.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

namespace fabplan::view {
namespace {

long long cell_key(int i, int j, int level) {
  return (static_cast<long long>(i + 4096) << 42) | (static_cast<long long>(j + 4096) << 21) | (level + 4096);
}

// Painter's order of unit cells (iso_picture.hpp), as one number: i + j + level, then level.
long long painter_key(int i, int j, int level) {
  return static_cast<long long>(i + j + level + 1'000'000) * 2'000'000 + level + 1'000'000;
}

// Calls visit(i, j, level) for each unit cell of a box.
template <class Visit>
void each_cell(const GridBox& g, Visit visit) {
  for (int di = 0; di < g.size_i; ++di) {
    for (int dj = 0; dj < g.size_j; ++dj) {
      for (int dl = 0; dl < g.height; ++dl) visit(g.i + di, g.j + dj, g.level + dl);
    }
  }
}

std::string clip_path(const std::string& id, const iso::Extent& e) {
  return "<clipPath id=\"" + id + "\"><rect x=\"" + iso::fmt(e.min_x) + "\" y=\"" + iso::fmt(e.min_y) + "\" width=\"" +
         iso::fmt(e.max_x - e.min_x) + "\" height=\"" + iso::fmt(e.max_y - e.min_y) + "\"/></clipPath>\n";
}

}  // namespace

struct PictureChain::Draw {
  long long key = 0;
  int i = 0;
  int j = 0;
  int level = 0;
  const GridBox* box = nullptr;
  GridBox::Style style = GridBox::Style::kBuilt;
};

PictureChain::PictureChain(std::ostream& defs, const PictureGrid& grid, const std::vector<GridBox>& goal,
                           const std::vector<GridBox>& all)
    : defs_(defs), grid_(grid) {
  const std::string plate = iso::plate_drawing(grid_, all, frame_);
  // A box's drawing lies in the hull of its corner cells' extents, top and bottom: the top back
  // corner is its highest point (the top of a tall box was cut off when only the front cell of
  // its top level was seen).
  for (const GridBox& g : all) {
    for (const int level : {g.level, g.level + g.height - 1}) {
      for (const int i : {g.i, g.i + g.size_i - 1}) {
        for (const int j : {g.j, g.j + g.size_j - 1}) frame_.see(iso::cell_extent(grid_, i, j, level));
      }
    }
  }
  std::vector<Draw> ghosts;
  for (const GridBox& g : goal) {
    each_cell(g, [&](int i, int j, int l) {
      ghosts.push_back({painter_key(i, j, l), i, j, l, &g, GridBox::Style::kGhost});
    });
  }
  const std::string body = draws_text(ghosts);
  defs_ << "<g id=\"backdrop\">\n" << plate << body << "</g>\n";
}

std::string PictureChain::new_id(char prefix) { return prefix + std::to_string(next_id_++); }

// A shared drawing of one unit cell, defined on first use, placed at its cell.
std::string PictureChain::use_cell(const GridBox& box, GridBox::Style style, int i, int j, int level) {
  const iso::CellEdges edges = iso::cell_edges(box, i, j, level);
  const std::string key = std::to_string(static_cast<int>(style)) + box.rgb + std::to_string(edges.bits());
  auto [it, added] = symbols_.try_emplace(key);
  if (added) {
    it->second = new_id('c');
    defs_ << "<g id=\"" << it->second << "\">\n" << iso::cell_drawing(grid_, style, box.rgb, edges) << "</g>\n";
  }
  const iso::Point at = iso::cell_origin(grid_, i, j, level);
  return "<use href=\"#" + it->second + "\" x=\"" + iso::fmt(at.x) + "\" y=\"" + iso::fmt(at.y) + "\"/>\n";
}

std::string PictureChain::draws_text(std::vector<Draw>& draws) {
  std::stable_sort(draws.begin(), draws.end(), [](const Draw& a, const Draw& b) { return a.key < b.key; });
  std::string text;
  for (const Draw& d : draws) text += use_cell(*d.box, d.style, d.i, d.j, d.level);
  return text;
}

void PictureChain::occupy(std::uint32_t handle, bool on) {
  each_cell(bricks_[handle], [&](int i, int j, int l) {
    std::vector<std::uint32_t>& at = occupied_[cell_key(i, j, l)];
    if (on) {
      at.push_back(handle);
    } else {
      at.erase(std::remove(at.begin(), at.end(), handle), at.end());
    }
  });
  standing_[handle] = on;
}

std::uint32_t PictureChain::stand(const GridBox& box) {
  const auto handle = static_cast<std::uint32_t>(bricks_.size());
  bricks_.push_back(box);
  bricks_.back().style = GridBox::Style::kBuilt;
  standing_.push_back(false);
  occupy(handle, true);
  min_level_ = std::min(min_level_, box.level);
  max_level_ = std::max(max_level_, box.level + box.height - 1);
  min_sum_ = std::min(min_sum_, box.i + box.j);
  max_sum_ = std::max(max_sum_, box.i + box.j + box.size_i + box.size_j - 2);
  return handle;
}

std::uint32_t PictureChain::add_built(const GridBox& box) {
  stale_ = true;  // in no patch: the next picture draws it in a new base
  return stand(box);
}

void PictureChain::remove_built(std::uint32_t handle) {
  if (handle >= bricks_.size() || !standing_[handle]) return;
  occupy(handle, false);
  stale_ = true;
}

// The built cells whose drawing can reach into `clip` and that come after `min_key`
// in painter's order: the ones that can hide a new brick there. Only cells near the
// clip are looked at: stud columns i - j under it and, per level, the few i + j on it.
std::vector<PictureChain::Draw> PictureChain::built_in_front(const iso::Extent& clip, long long min_key) const {
  std::vector<Draw> found;
  const double column = grid_.pitch * std::sqrt(3.0) / 2.0;  // projected x per unit of i - j
  const double half = grid_.pitch / 2.0;                     // projected y per unit of i + j
  const double level_h = grid_.level;
  const double pad = iso::cell_pad(grid_);
  const int c0 = static_cast<int>(std::floor(clip.min_x / column)) - 2;
  const int c1 = static_cast<int>(std::ceil(clip.max_x / column)) + 2;
  // A cell's drawing spans y in [h s - L (level + 1), h s + 2 h - L level] (s = i + j, h half a
  // pitch, L a level; DUPLO: 20 s - 24 (level + 1) to 20 s + 40 - 24 level), padded, and the built
  // cells' s lie in [min_sum_, max_sum_]: so only a band of levels, as wide as the plate allows
  // and not as tall as the structure, can reach the clip.
  const int low =
      std::max(min_level_, static_cast<int>(std::floor((half * min_sum_ - level_h - clip.max_y - pad) / level_h)));
  const int high =
      std::min(max_level_, static_cast<int>(std::ceil((half * max_sum_ + grid_.pitch + pad - clip.min_y) / level_h)));
  for (int level = low; level <= high; ++level) {
    const int s0 = static_cast<int>(std::floor((clip.min_y - grid_.pitch - 2 * pad + level_h * level) / half)) - 1;
    const int s1 = static_cast<int>(std::ceil((clip.max_y + 2 * pad + level_h * (level + 1)) / half)) + 1;
    for (int c = c0; c <= c1; ++c) {
      for (int s = s0; s <= s1; ++s) {
        if ((s + c) % 2 != 0) continue;
        const int i = (s + c) / 2;
        const int j = (s - c) / 2;
        const auto at = occupied_.find(cell_key(i, j, level));
        if (at == occupied_.end() || painter_key(i, j, level) <= min_key) continue;
        if (!iso::cell_extent(grid_, i, j, level).overlaps(clip)) continue;
        for (const std::uint32_t h : at->second) found.push_back({painter_key(i, j, level), i, j, level, &bricks_[h]});
      }
    }
  }
  return found;
}

// A full drawing of what stands, for a chain to start on.
void PictureChain::rebase() {
  std::vector<Draw> draws;
  for (std::uint32_t h = 0; h < bricks_.size(); ++h) {
    if (!standing_[h]) continue;
    const GridBox& g = bricks_[h];
    each_cell(g, [&](int i, int j, int l) { draws.push_back({painter_key(i, j, l), i, j, l, &g}); });
  }
  base_ = new_id('b');
  const std::string body = draws_text(draws);
  defs_ << "<g id=\"" << base_ << "\">\n" << body << "</g>\n";
  chunks_.clear();
  stale_ = false;
}

// Binary counter: a new patch counts 1; two neighbours of the same count merge.
void PictureChain::push_patch(const std::string& id) {
  chunks_.emplace_back(id, 1);
  while (chunks_.size() >= 2 && chunks_[chunks_.size() - 1].second == chunks_[chunks_.size() - 2].second) {
    const auto top = chunks_.back();
    chunks_.pop_back();
    auto& below = chunks_.back();
    const std::string merged = new_id('m');
    defs_ << "<g id=\"" << merged << "\" data-of=\"" << below.first << " " << top.first << "\"/>\n";
    below = {merged, below.second + top.second};
  }
}

StepPicture PictureChain::picture(const std::vector<FreshBrick>& fresh) {
  if (stale_) rebase();
  std::vector<Draw> added;  // the fresh bricks' cells, highlighted
  iso::Extent clip;
  long long min_key = painter_key(1 << 20, 0, 0);
  for (const FreshBrick& f : fresh) {
    const GridBox& g = f.box;
    each_cell(g, [&](int i, int j, int l) {
      added.push_back({painter_key(i, j, l), i, j, l, &f.box, GridBox::Style::kNew});
      clip.see(iso::cell_extent(grid_, i, j, l));
      min_key = std::min(min_key, painter_key(i, j, l));
    });
  }
  StepPicture out;
  out.layers = "backdrop" + (base_.empty() ? "" : " " + base_);
  for (const auto& [id, count] : chunks_) out.layers += " " + id;
  if (added.empty()) return out;  // nothing drawable was put down
  const std::vector<Draw> in_front = built_in_front(clip, min_key);
  const std::string clip_id = new_id('k');
  defs_ << clip_path(clip_id, clip);
  std::vector<Draw> shown = added;
  shown.insert(shown.end(), in_front.begin(), in_front.end());
  const std::string step_patch = new_id('s');
  out.layers += " " + step_patch;
  const std::string patch = draws_text(shown);
  defs_ << "<g id=\"" << step_patch << "\" clip-path=\"url(#" << clip_id << ")\">\n" << patch << "</g>\n";
  // What stays joins the chain as a patch of its own, drawn as built.
  std::vector<Draw> staying = in_front;
  for (const FreshBrick& f : fresh) {
    if (!f.stays) continue;
    out.handles.push_back(stand(f.box));
    const GridBox& g = bricks_.back();
    each_cell(g, [&](int i, int j, int l) { staying.push_back({painter_key(i, j, l), i, j, l, &g}); });
  }
  if (out.handles.empty()) return out;
  const std::string id = new_id('d');
  const std::string body = draws_text(staying);
  defs_ << "<g id=\"" << id << "\" clip-path=\"url(#" << clip_id << ")\">\n" << body << "</g>\n";
  push_patch(id);
  return out;
}

}  // namespace fabplan::view
