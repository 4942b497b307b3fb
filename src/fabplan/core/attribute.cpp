#include "fabplan/core/attribute.hpp"

#include <stdexcept>

namespace fabplan {
namespace {

// splitmix64: a fast, well-mixed 64-bit hash (Steele, Lea, Flood 2014).
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

std::uint64_t hash_key(const AttributeKey& key) {
  std::uint64_t h = mix(key.type);
  h = mix(h ^ static_cast<std::uint32_t>(key.part_a));
  h = mix(h ^ static_cast<std::uint32_t>(key.part_b));
  for (std::int32_t v : key.data) h = mix(h ^ static_cast<std::uint32_t>(v));
  return h;
}

}  // namespace

std::size_t AttributeTable::KeyHash::operator()(const AttributeKey& key) const noexcept {
  return static_cast<std::size_t>(hash_key(key));
}

AttributeType AttributeTable::register_type(std::string name) {
  for (std::size_t t = 0; t < type_names_.size(); ++t) {
    if (type_names_[t] == name) return static_cast<AttributeType>(t);
  }
  if (type_names_.size() >= 0xffff) throw std::length_error("too many attribute types");
  type_names_.push_back(std::move(name));
  return static_cast<AttributeType>(type_names_.size() - 1);
}

AttributeId AttributeTable::intern(const AttributeKey& key, AttributeTraits traits) {
  auto [it, inserted] = index_.try_emplace(key, static_cast<AttributeId>(entries_.size()));
  if (inserted) {
    if (entries_.size() >= kMissing) throw std::length_error("attribute table full");
    // Further mixes keep the Zobrist values independent of the bucket hash and of each other.
    const std::uint64_t h = hash_key(key);
    entries_.push_back(Entry{key, traits, mix(h ^ 0x5bd1e9955bd1e995ull), mix(mix(h ^ 0xc2b2ae3d27d4eb4full))});
  }
  return it->second;
}

AttributeId AttributeTable::find(const AttributeKey& key) const {
  auto it = index_.find(key);
  return it == index_.end() ? kMissing : it->second;
}

}  // namespace fabplan
