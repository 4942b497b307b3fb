#include "fabplan/search/situation_index.hpp"

#include "fabplan/core/heap_tuning.hpp"

namespace fabplan::search {

void SituationIndex::grow() {
  std::vector<Slot> old;
  old.reserve(slots_.size() * 2);
  populate(old.data(), old.capacity() * sizeof(Slot));
  old.resize(slots_.size() * 2);
  old.swap(slots_);
  --shift_;
  for (const Slot& s : old) {
    if (s.node == kEmpty) continue;
    std::size_t k = slot_of(s.tag);
    while (slots_[k].node != kEmpty) k = (k + 1) & (slots_.size() - 1);
    slots_[k] = s;
  }
}

}  // namespace fabplan::search
