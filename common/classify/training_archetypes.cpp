#include "classify/training_archetypes.h"

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <random>
#include <sstream>
#include <stdexcept>

namespace gbc {

namespace {

// Deterministic variation of one object: own uniform deviates from std::mt19937_64 (whose
// sequence the standard fixes), seeded from (seed, category, variant) by splitmix64.
class Vary {
 public:
  Vary(std::uint64_t seed, int category, int variant) : on_(variant > 0) {
    std::uint64_t z = seed ^ (0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(category + 1)) ^
                      (0xBF58476D1CE4E5B9ULL * static_cast<std::uint64_t>(variant + 1));
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    rng_.seed(z ^ (z >> 31));
  }
  /// nominal for variant 0, else uniform in [lo, hi].
  double in(double lo, double hi, double nominal) {
    const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;  // drawn always: same stream
    return on_ ? lo + (hi - lo) * u : nominal;
  }
  /// x times a factor in [0.8, 1.25] (1 for variant 0).
  double size(double x, double lo = 0.8, double hi = 1.25) { return x * in(lo, hi, 1.0); }
  /// A round cross-section's e2: [0.7, 1] (1 for variant 0). Thesis 3.5.2: the grasped part
  /// is the same whether a part is rounded or squared, so no label may hang on an exact 1.
  double round() { return in(0.7, 1.0, 1.0); }
  /// A flat-ended profile's e1: [0.1, 0.3] (0.1 for variant 0).
  double flat() { return in(0.1, 0.3, 0.1); }
  /// The tapering of a tool's handle, which often swells or narrows along its length: +-0.2.
  double handle_taper() { return in(-0.2, 0.2, 0.0); }

 private:
  std::mt19937_64 rng_;
  bool on_;
};

SuperquadricParameters shape(double a1, double a2, double a3, double e1, double e2, double x, double y,
                             double z) {
  SuperquadricParameters p;
  p.size = Eigen::Vector3d(a1, a2, a3);
  p.e1 = e1;
  p.e2 = e2;
  p.translation = Eigen::Vector3d(x, y, z);
  return p;
}

// Local z along world +x (local x then points along world -z).
Eigen::Matrix3d z_along_x() { return Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

// A bent tube whose axis is an arc of radius `radius` turning by gamma either side of its
// middle (total 2 gamma), lying in the xz plane, bending towards local x. Placed by the caller.
SuperquadricParameters arc(double a1, double a2, double radius, double gamma, double e1) {
  SuperquadricParameters p = shape(a1, a2, gamma * radius, e1, 1.0, 0.0, 0.0, 0.0);
  p.k = 1.0 / radius;
  p.alpha = 0.0;
  return p;
}

// A vertical C handle on the side (+x) of a body whose wall is at x = wall, centred at height
// z: the arc's ends sink `sink` into the wall whatever the bending angle (thesis fig. C.2a).
SuperquadricParameters side_handle(double a1, double a2, double radius, double gamma, double wall,
                                   double sink, double z) {
  SuperquadricParameters p = arc(a1, a2, radius, gamma, 0.1);
  // Local x turned to world -x (bends back towards the body); the ends lie radius (1 - cos g)
  // back from the apex.
  p.rotation = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.translation = Eigen::Vector3d(wall - sink + radius * (1.0 - std::cos(gamma)), 0.0, z);
  return p;
}

// An arc over the top (bail, bag handle, crook): apex above, bending down, ends at height
// `ends_z`, centred on x = x0.
SuperquadricParameters top_arc(double a1, double a2, double radius, double gamma, double ends_z, double x0) {
  SuperquadricParameters p = arc(a1, a2, radius, gamma, 0.1);
  p.rotation = z_along_x();  // local x -> world -z: bends down
  p.translation = Eigen::Vector3d(x0, 0.0, ends_z + radius * (1.0 - std::cos(gamma)));
  return p;
}

struct Built {
  std::vector<SuperquadricParameters> parts;
  std::vector<std::string> names;
  int grasped;
  std::string reason;
};

// ---- training archetypes (two parts each) ---------------------------------------------------

Built mug(Vary& v) {
  const double r = v.size(0.04), hz = v.size(0.05);
  SuperquadricParameters body = shape(r, r, hz, v.in(0.1, 0.2, 0.1), v.round(), 0.0, 0.0, hz);
  const double radius = std::min(v.size(0.032, 0.85, 1.2), 0.75 * hz);
  const double gamma = v.in(1.35, 1.75, M_PI / 2);
  SuperquadricParameters handle =
      side_handle(v.size(0.006), v.size(0.009), radius, gamma, r, 0.006, hz);
  handle.e2 = v.in(0.4, 1.0, 1.0);
  return {{body, handle}, {"body", "handle"}, 1,
          "a mug is lifted by its handle: the body may be hot or full and is too wide to pinch"};
}

Built bucket(Vary& v) {
  const double r = v.size(0.11), hz = v.size(0.11);
  SuperquadricParameters body = shape(r, r, hz, v.in(0.1, 0.2, 0.1), v.round(), 0.0, 0.0, hz);
  body.kx = body.ky = v.in(0.1, 0.25, 0.15);  // widens upwards
  const double top_radius = r * (1.0 + body.kx);
  const double t = v.size(0.0065, 0.85, 1.2);
  SuperquadricParameters bail =
      top_arc(t, t, 0.95 * top_radius, v.in(1.45, 1.65, 1.55), 2.0 * hz - 0.012, 0.0);
  bail.e2 = v.round();
  return {{body, bail}, {"body", "bail"}, 1,
          "a bucket is carried by its bail: the body is far too wide for a hand and holds the load"};
}

Built maraca(Vary& v) {
  // A round or elongated head on a thin straight handle from half as long as the head to as
  // long (a maraca, a rattle, a hand-held microphone, an ice lolly on its stick): the head is
  // the larger part, the handle the grasped one. The head's radius is 0.3-0.95 of its
  // half-height, the handle 0.12-0.35 as thick as the head.
  const double hz = v.size(0.045), hr = hz * v.in(0.3, 0.95, 0.78);
  const double len = hz * v.in(0.5, 1.0, 0.9);
  const double t = hr * v.in(0.12, 0.35, 0.26);
  SuperquadricParameters handle = shape(t, t, len, v.in(0.1, 0.5, 0.3), v.round(), 0.0, 0.0, len);
  handle.kx = handle.ky = v.handle_taper();
  SuperquadricParameters head = shape(hr, hr, hz, v.in(0.7, 1.0, 0.9), v.round(), 0.0, 0.0, 2.0 * len + hz - 0.008);
  head.kx = head.ky = v.in(-0.2, 0.1, 0.0);
  return {{head, handle}, {"head", "handle"}, 1,
          "a maraca is shaken by its thin handle: the round head holds the beads, and a hand closed around "
          "it would muffle them; a microphone, a rattle or an ice lolly is held the same way"};
}

Built bottle(Vary& v) {
  const double r = v.size(0.036), hz = v.size(0.10);
  SuperquadricParameters body = shape(r, r, hz, v.in(0.15, 0.3, 0.2), v.round(), 0.0, 0.0, hz);
  const double nr = v.size(0.013, 0.85, 1.2), nz = v.size(0.045);
  SuperquadricParameters neck = shape(nr, nr, nz, v.flat(), v.round(), 0.0, 0.0, 2.0 * hz + nz - 0.01);
  neck.kx = neck.ky = -v.in(0.15, 0.4, 0.3);  // narrows upwards
  return {{body, neck}, {"body", "neck"}, 0,
          "a full bottle is held by its body: the neck is small next to it and carries none of the weight "
          "(thesis fig. B.3b)"};
}

Built screwdriver(Vary& v) {
  // From stubby to precision screwdrivers: the handle's radius is 0.15-0.4 of its half-length,
  // the shaft 0.8-1.6 times as long as the handle and 0.15-0.35 times as thick.
  const double hz = v.size(0.05);
  const double r = hz * v.in(0.15, 0.4, 0.32);
  SuperquadricParameters handle = shape(r, r, hz, v.in(0.1, 0.5, 0.4), v.round(), 0.0, 0.0, hz);
  handle.kx = handle.ky = v.handle_taper();
  const double sr = r * v.in(0.15, 0.35, 0.25), sz = hz * v.in(0.8, 1.6, 1.2);
  SuperquadricParameters shaft = shape(sr, sr, sz, v.flat(), v.round(), 0.0, 0.0, 2.0 * hz + sz - 0.01);
  return {{handle, shaft}, {"handle", "shaft"}, 0,
          "a screwdriver is turned by its handle, thick enough for a power grasp; the shaft, several "
          "times thinner, is the working end (thesis fig. B.3a)"};
}

Built hammer(Vary& v) {
  // Hammers and mallets: the head's radius runs from about the handle's thickness to twice it
  // (a rubber mallet's head), its half-length from a third to half of the handle's.
  const double hz = v.size(0.15);
  const double ht = v.size(0.013);
  SuperquadricParameters handle =
      shape(ht * v.in(1.0, 1.4, 1.15), ht, hz, v.in(0.2, 0.9, 0.4), v.in(0.4, 1.0, 0.5), 0.0, 0.0, hz);
  handle.kx = handle.ky = v.handle_taper();
  const double r = ht * v.in(0.9, 2.0, 1.25), len = hz * v.in(0.25, 0.45, 0.37);
  SuperquadricParameters head = shape(r, r, len, v.in(0.1, 0.5, 0.2), v.round(), 0.0, 0.0, 2.0 * hz - 0.6 * r);
  head.rotation = z_along_x();
  return {{handle, head}, {"handle", "head"}, 0,
          "a hammer or a mallet is swung by its long handle, gripped away from the heavy head that strikes "
          "(thesis fig. B.3c)"};
}

Built frying_pan(Vary& v) {
  const double r = v.size(0.12), hz = v.size(0.025);
  SuperquadricParameters pan = shape(r, r, hz, v.flat(), v.round(), 0.0, 0.0, hz);
  const double len = v.size(0.09);
  SuperquadricParameters handle = shape(v.size(0.010), v.size(0.014), len, v.in(0.2, 0.9, 0.3), v.in(0.3, 1.0, 0.5),
                                        r + len - 0.015, 0.0, 1.2 * hz);
  handle.rotation = z_along_x();
  handle.kx = handle.ky = v.handle_taper();
  return {{pan, handle}, {"pan", "handle"}, 1,
          "a frying pan is held by its long handle, away from the hot, wide pan"};
}

Built spoon(Vary& v) {
  const double bx = v.size(0.035);
  SuperquadricParameters bowl = shape(bx, v.size(0.022), v.size(0.008), v.in(0.8, 1.0, 1.0), v.round(), 0.0, 0.0, 0.0);
  const double len = v.size(0.075);
  SuperquadricParameters handle = shape(v.size(0.004, 0.9, 1.2), v.size(0.009), len, v.in(0.2, 0.4, 0.3),
                                        v.in(0.2, 0.4, 0.3), bx + len - 0.012, 0.0, 0.002);
  handle.rotation = z_along_x();
  return {{bowl, handle}, {"bowl", "handle"}, 1,
          "a spoon is held by its handle; the bowl goes into the food"};
}

Built knife(Vary& v) {
  // From paring knives (blade shorter than the handle) to chef's knives (nearly twice as long).
  const double hl = v.size(0.055);
  const double len = hl * v.in(1.3, 2.0, 1.64);
  SuperquadricParameters blade =
      shape(v.size(0.014), v.size(0.003, 0.6, 1.2), len, 0.1, 0.1, len - 0.008, 0.0, 0.0);
  blade.rotation = z_along_x();  // local x (blade height) vertical, y the thickness
  blade.kx = -v.in(0.0, 0.5, 0.3);  // narrowing towards its tip (+x), or not at all (a file, a bread knife)
  // Straight (a file, a bread knife) or curving up to the tip (a chef's or a skinning knife).
  const double curve = v.in(0.0, 0.6, 0.0);
  if (curve > 0.05) {
    blade.k = curve / len;
    blade.alpha = M_PI;  // bends towards local -x: world +z, the back of the blade
  }
  // Handles from square-ended to rounded (e1 0.2-0.9).
  SuperquadricParameters handle =
      shape(v.size(0.012), v.size(0.009), hl, v.in(0.2, 0.9, 0.3), v.in(0.4, 0.9, 0.5), -hl + 0.008, 0.0, 0.0);
  handle.kx = handle.ky = v.handle_taper();
  handle.rotation = z_along_x();
  return {{blade, handle}, {"blade", "handle"}, 1,
          "a knife is held by its thicker handle; the flat blade, straight or curved, cuts"};
}

Built brandy_glass(Vary& v) {
  // The base is a small flat foot, or a short stem (at most 0.3 of the bowl's height) where foot
  // and stem merge into one small part.
  const double br = v.size(0.045), bz = v.size(0.05);
  const bool stem = v.in(0.0, 1.0, 0.0) < 0.5;
  const double fz = stem ? bz * v.in(0.1, 0.25, 0.2) : v.size(0.005);
  const double fr = stem ? v.size(0.007, 0.7, 1.4) : v.size(0.03);
  SuperquadricParameters foot = shape(fr, fr, fz, v.flat(), v.round(), 0.0, 0.0, fz);
  SuperquadricParameters bowl = shape(br, br, bz, v.in(0.8, 1.0, 1.0), v.round(), 0.0, 0.0, 2.0 * fz + bz - 0.008);
  bowl.kx = bowl.ky = v.in(-0.15, 0.05, 0.0);
  return {{bowl, foot}, {"bowl", "foot"}, 0,
          "a brandy glass is cupped by its bowl, which the hand warms; the base, a small flat foot or a "
          "short stem, is too small to hold (thesis 3.3, fig. 3.6c)"};
}

Built cane(Vary& v) {
  const double r = v.size(0.012, 0.85, 1.2), hz = v.size(0.40, 0.85, 1.15);
  SuperquadricParameters shaft = shape(r, r, hz, v.in(0.1, 0.5, 0.3), v.round(), 0.0, 0.0, hz);
  const double radius = v.size(0.05), gamma = v.in(1.4, 1.7, 1.55);
  // The crook starts at the shaft's top and hooks over to the +x side.
  SuperquadricParameters crook = top_arc(r, r, radius, gamma, 2.0 * hz - r, radius * std::sin(gamma));
  crook.e2 = shaft.e2;
  return {{shaft, crook}, {"shaft", "crook"}, 1,
          "a cane is held by its crook, where the palm rests on top of the long shaft"};
}

Built funnel(Vary& v) {
  const double r = v.size(0.06), hz = v.size(0.05);
  SuperquadricParameters body = shape(r, r, hz, v.flat(), v.round(), 0.0, 0.0, hz);
  body.kx = body.ky = v.in(0.5, 0.75, 0.65);  // a cone widening upwards
  const double sr = std::min(v.size(0.008), 0.8 * r * (1.0 - body.kx)), sz = v.size(0.04);
  SuperquadricParameters spout = shape(sr, sr, sz, v.flat(), v.round(), 0.0, 0.0, -sz + 0.01);
  return {{body, spout}, {"body", "spout"}, 0,
          "a funnel is held by its tapered body; the thin spout goes into the neck being filled"};
}

// ---- held-out multi-part objects (thesis 5.1.2) ---------------------------------------------

Built glass(Vary& v, double bowl_r, double bowl_z, double taper, double stem_r, double stem_z, double foot_r,
            int grasped, const std::string& reason) {
  const double fz = v.size(0.005), fr = v.size(foot_r);
  SuperquadricParameters foot = shape(fr, fr, fz, 0.2, 1.0, 0.0, 0.0, fz);
  const double sr = v.size(stem_r, 0.85, 1.2), sz = v.size(stem_z, 0.85, 1.2);
  SuperquadricParameters stem = shape(sr, sr, sz, 0.1, 1.0, 0.0, 0.0, 2.0 * fz + sz - 0.003);
  const double br = v.size(bowl_r, 0.85, 1.15), bz = v.size(bowl_z, 0.85, 1.15);
  SuperquadricParameters bowl =
      shape(br, br, bz, v.in(0.7, 0.9, 0.8), 1.0, 0.0, 0.0, 2.0 * fz + 2.0 * sz + bz - 0.009);
  bowl.kx = bowl.ky = taper + v.in(-0.05, 0.05, 0.0);
  return {{bowl, stem, foot}, {"bowl", "stem", "foot"}, grasped, reason};
}

Built wine_glass(Vary& v) {
  return glass(v, 0.04, 0.055, -0.2, 0.005, 0.04, 0.035, 1,
               "a wine glass is held by its long stem so as not to warm or smear the bowl (thesis 3.3)");
}

Built champagne_flute(Vary& v) {
  return glass(v, 0.026, 0.075, -0.1, 0.0045, 0.045, 0.032, 1,
               "a champagne flute is held by its stem, which keeps the hand off the narrow bowl (thesis 3.3)");
}

Built brandy_glass_with_stem(Vary& v) {
  return glass(v, 0.05, 0.055, 0.0, 0.006, 0.012, 0.035, 0,
               "a brandy glass has a short stem: the hand cups the wide bowl to warm it (thesis 3.3)");
}

Built tapered_mug(Vary& v) {
  const double r = v.size(0.04), hz = v.size(0.05);
  SuperquadricParameters body = shape(r, r, hz, 0.1, 1.0, 0.0, 0.0, hz);
  body.kx = body.ky = v.in(0.15, 0.3, 0.2) * (v.in(0.0, 1.0, 1.0) < 0.5 ? -1.0 : 1.0);
  const double radius = std::min(v.size(0.03, 0.85, 1.15), 0.7 * hz);
  SuperquadricParameters handle =
      side_handle(v.size(0.006), v.size(0.009), radius, v.in(1.4, 1.7, M_PI / 2), r, 0.008, hz);
  return {{body, handle}, {"body", "handle"}, 1, "a mug, tapered or not, is lifted by its handle"};
}

Built knife_with_bolster(Vary& v) {
  Built k = knife(v);
  // A short, slightly thicker block between blade and handle.
  const double bl = v.size(0.008);
  SuperquadricParameters bolster = shape(v.size(0.013), v.size(0.0065), bl, 0.2, 0.3, 0.0, 0.0, 0.0);
  bolster.rotation = z_along_x();
  k.parts.push_back(bolster);
  k.names.push_back("bolster");
  k.reason = "a knife with a bolster is still held by its handle";
  return k;
}

Built claw_hammer(Vary& v) {
  Built h = hammer(v);
  const SuperquadricParameters& head = h.parts[1];
  // The claw: a bent, tapering box continuing the head on the -x side and curling down.
  const double radius = v.size(0.05), gamma = v.in(0.4, 0.6, 0.5);
  SuperquadricParameters claw = arc(v.size(0.006), v.size(0.012), radius, gamma, 0.2);
  claw.e2 = 0.2;
  claw.kx = -0.3;
  // Local z along world -x, local x pointing down (-z): bends down as it goes out.
  claw.rotation = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                  Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double x0 = -head.size.z() - claw.size.z() + 0.012;
  claw.translation = Eigen::Vector3d(x0, 0.0, head.translation.z());
  h.parts.push_back(claw);
  h.names.push_back("claw");
  h.reason = "a claw hammer is still swung by its handle";
  return h;
}

struct Entry {
  const char* name;
  std::function<Built(Vary&)> build;
};

const std::vector<Entry>& training_entries() {
  static const std::vector<Entry> entries = {
      {"mug", mug},         {"bucket", bucket},         {"maraca", maraca},
      {"bottle", bottle},   {"screwdriver", screwdriver}, {"hammer", hammer},
      {"frying_pan", frying_pan}, {"spoon", spoon},     {"knife", knife},
      {"brandy_glass", brandy_glass}, {"cane", cane},   {"funnel", funnel},
  };
  return entries;
}

const std::vector<Entry>& held_out_entries() {
  static const std::vector<Entry> entries = {
      {"wine_glass", wine_glass},
      {"champagne_flute", champagne_flute},
      {"brandy_glass_with_stem", brandy_glass_with_stem},
      {"tapered_mug", tapered_mug},
      {"knife_with_bolster", knife_with_bolster},
      {"claw_hammer", claw_hammer},
  };
  return entries;
}

LabelledObjectSpec make(const std::vector<Entry>& entries, int offset, const std::string& name, int variant,
                        std::uint64_t seed, const char* what) {
  if (variant < 0) {
    throw std::invalid_argument(std::string(what) + ": variant must be >= 0, got " + std::to_string(variant));
  }
  for (size_t i = 0; i < entries.size(); ++i) {
    if (name != entries[i].name) continue;
    Vary vary(seed, offset + static_cast<int>(i), variant);
    Built b = entries[i].build(vary);
    LabelledObjectSpec spec;
    spec.category = name;
    spec.variant = variant;
    for (const SuperquadricParameters& p : b.parts) spec.parts.emplace_back(p);
    spec.part_names = std::move(b.names);
    spec.grasped = b.grasped;
    spec.reason = std::move(b.reason);
    return spec;
  }
  std::ostringstream msg;
  msg << what << ": unknown object '" << name << "'; known:";
  for (const Entry& e : entries) msg << " " << e.name;
  throw std::invalid_argument(msg.str());
}

std::vector<std::string> names_of(const std::vector<Entry>& entries) {
  std::vector<std::string> names;
  for (const Entry& e : entries) names.emplace_back(e.name);
  return names;
}

}  // namespace

std::vector<std::string> list_training_archetypes() { return names_of(training_entries()); }

std::vector<std::string> list_held_out_objects() { return names_of(held_out_entries()); }

LabelledObjectSpec make_training_object(const std::string& name, int variant, std::uint64_t seed) {
  return make(training_entries(), 0, name, variant, seed, "make_training_object");
}

LabelledObjectSpec make_held_out_object(const std::string& name, int variant, std::uint64_t seed) {
  return make(held_out_entries(), 100, name, variant, seed, "make_held_out_object");
}

std::vector<LabelledObjectSpec> make_training_set(int variants, std::uint64_t seed) {
  if (variants < 1) throw std::invalid_argument("make_training_set: variants must be >= 1, got " + std::to_string(variants));
  std::vector<LabelledObjectSpec> set;
  for (const std::string& name : list_training_archetypes()) {
    for (int v = 0; v < variants; ++v) set.push_back(make_training_object(name, v, seed));
  }
  return set;
}

}  // namespace gbc
