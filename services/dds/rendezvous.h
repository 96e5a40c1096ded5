#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gbc::dds {

/// 64-bit FNV-1a of `text` finished by the splitmix64 mixer: the same value on every host,
/// compiler and run (std::hash promises none of that, and instances on different hosts must
/// agree on who owns a request).
std::uint64_t stable_hash(const std::string& text);

/// Rendezvous (highest random weight) hashing, Thaler & Ravishankar 1998: the instance whose
/// stable_hash(instance + '\n' + key) is largest owns `key`. Every instance that knows the same
/// live set computes the same owner without talking to anyone; when an instance leaves, only the
/// keys it owned move (each to the next-highest instance), spread evenly over the survivors.
/// @param instances the live instances of one stage (any order; duplicates are harmless).
/// @return index into `instances` of the owner, or -1 when `instances` is empty.
int rendezvous_owner(const std::vector<std::string>& instances, const std::string& key);

}  // namespace gbc::dds
