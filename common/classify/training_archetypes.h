#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "superquadric/superquadric.h"

namespace gbc {

// The classifier's training objects (thesis 3.6.2, appendix B): two-superquadric assemblies of
// everyday objects, each labelled with the part a person grasps, and the multi-part objects of
// the same categories held out for testing (thesis 5.1.2). Dimensions in metres; objects
// stand on z = 0 or lie along +x. Appendix B's eight grasp-relevant primitives (cylinder,
// box, ellipsoid, tapered cylinder / box, bent cylinder / box, each flat, elongated or
// "full") appear as: cylinder (mug body, screwdriver handle), flat cylinder (pan, brandy foot),
// elongated cylinder (screwdriver shaft, cane, bottle neck), box (handbag), flat box (knife
// blade, spoon handle), ellipsoid (brandy bowl, spoon bowl), tapered cylinder (funnel,
// bucket, bottle neck) and bent cylinder / box (mug and handbag handles, bail, crook).
//
// Variants (thesis 3.6.2: "we vary some properties ... such as the size, the bending angle or
// the tapering parameters without changing the whole appearance of the object"): every size
// is scaled by its own factor in about [0.8, 1.25], bending angles by about +-15 %, tapering
// by about +-0.1 and exponents a little, within the ranges that keep the object what it is
// (a mug's handle still reaches the body, a screwdriver's shaft stays thinner than its
// handle). Variant 0 is the archetype itself, unvaried.

/// A labelled object to generate: its parts and which one a person grasps.
struct LabelledObjectSpec {
  std::string category;                 ///< archetype or held-out object name, e.g. "mug"
  int variant = 0;                      ///< 0: the archetype itself; > 0 randomly varied
  std::vector<Superquadric> parts;      ///< the superquadrics, world frame, m
  std::vector<std::string> part_names;  ///< one per part, e.g. {"body", "handle"}
  int grasped = 0;                      ///< index of the part a person grasps
  std::string reason;                   ///< why people grasp that part (one sentence)
};

/// The twelve training archetypes, in a stable order: mug, bucket, handbag, bottle,
/// screwdriver, hammer, frying_pan, spoon, knife, brandy_glass, cane, funnel.
std::vector<std::string> list_training_archetypes();

/// One training object: archetype `name`, variant `variant` (0: unvaried), deterministic in
/// (name, variant, seed) on every platform (own uniform deviates from std::mt19937_64).
/// @throws std::invalid_argument on an unknown name (message lists the known ones) or a
///         negative variant.
LabelledObjectSpec make_training_object(const std::string& name, int variant, std::uint64_t seed);

/// The whole training set: every archetype x `variants` variants (thesis: 12 x 72 = 864),
/// archetype-major.
/// @throws std::invalid_argument if variants < 1.
std::vector<LabelledObjectSpec> make_training_set(int variants = 72, std::uint64_t seed = 1);

/// Held-out multi-part objects of the training categories (thesis 5.1.2), never trained on:
/// wine_glass, champagne_flute (-> stem), brandy_glass_with_stem (-> bowl),
/// tapered_mug (-> handle), knife_with_bolster (-> handle), claw_hammer (-> handle).
std::vector<std::string> list_held_out_objects();

/// One held-out object, deterministic in (name, variant, seed) like make_training_object.
/// @throws std::invalid_argument on an unknown name or a negative variant.
LabelledObjectSpec make_held_out_object(const std::string& name, int variant, std::uint64_t seed);

}  // namespace gbc
