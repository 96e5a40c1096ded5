#include "dds/rendezvous.h"

namespace gbc::dds {

std::uint64_t stable_hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a offset basis
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;  // FNV prime
  }
  // splitmix64 finaliser: FNV alone mixes the last bytes poorly.
  h += 0x9e3779b97f4a7c15ULL;
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ULL;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}

int rendezvous_owner(const std::vector<std::string>& instances, const std::string& key) {
  int best = -1;
  std::uint64_t best_weight = 0;
  for (size_t i = 0; i < instances.size(); ++i) {
    const std::uint64_t w = stable_hash(instances[i] + '\n' + key);
    // Ties (astronomically rare) go to the smaller name so that every instance agrees.
    if (best < 0 || w > best_weight || (w == best_weight && instances[i] < instances[static_cast<size_t>(best)])) {
      best = static_cast<int>(i);
      best_weight = w;
    }
  }
  return best;
}

}  // namespace gbc::dds
