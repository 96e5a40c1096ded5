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
// "full") appear as: cylinder (mug body, screwdriver handle, mallet head), flat cylinder (pan,
// brandy foot), elongated cylinder (screwdriver shaft, cane, bottle neck, maraca handle), flat
// box (knife blade, spoon handle), ellipsoid (brandy bowl, spoon bowl, maraca head), tapered
// cylinder (funnel, bucket, bottle neck), bent cylinder (mug handle, bail, crook) and bent flat
// box (a curved knife blade).
//
// The list is the issue's, refined: the handbag (a box with a bent handle: grasped by the
// handle, as the mug and the bucket already teach) gave way to the maraca (a round or
// elongated head on a thin handle at most as long: grasped by the handle), without which no
// training pair has a slim straight part beating a round, larger one, as a wine glass's stem
// does; the brandy glass's base is a flat foot or a short stem (a short stem loses to the
// bowl).
//
// Variants (thesis 3.6.2: "we vary some properties ... such as the size, the bending angle or
// the tapering parameters without changing the whole appearance of the object"): sizes are
// scaled by their own factors in about [0.8, 1.25] or drawn as ratios to the part they belong
// with (a screwdriver's shaft 0.8-1.6 times as long as its handle and 0.15-0.35 times as
// thick; a hammer's head from the handle's thickness to twice it, as on a mallet; a knife's
// blade 1.3-2 times its handle), bending angles by about +-15 % (a knife blade straight or
// curved by up to 0.6 rad), tapering by about +-0.1 (tool handles +-0.2: they swell or
// narrow), and exponents within their class: round cross-sections e2 in [0.7, 1], flat ends e1
// in [0.1, 0.3], handles from square-ended to rounded. Thesis 3.5.2: the grasped part is the
// same whether a part is squared or rounded, so no label may hang on an exact exponent (real
// fits never give one). Variant 0 is the archetype itself, unvaried.

/// A labelled object to generate: its parts and which one a person grasps.
struct LabelledObjectSpec {
  std::string category;                 ///< archetype or held-out object name, e.g. "mug"
  int variant = 0;                      ///< 0: the archetype itself; > 0 randomly varied
  std::vector<Superquadric> parts;      ///< the superquadrics, world frame, m
  std::vector<std::string> part_names;  ///< one per part, e.g. {"body", "handle"}
  int grasped = 0;                      ///< index of the part a person grasps
  std::string reason;                   ///< why people grasp that part (one sentence)
};

/// The twelve training archetypes, in a stable order: mug, bucket, maraca, bottle,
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
