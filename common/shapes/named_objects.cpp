#include "shapes/named_objects.h"

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "shapes/uv_sphere.h"

namespace gbc {

namespace {

struct Part {
  std::string name;
  SuperquadricParameters p;
};

struct Entry {
  std::string name;
  std::string description;
  int default_vertices;
  std::function<std::vector<Part>()> parts;  // empty for sphere_762 (built directly)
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

constexpr double kSphereRadius = 0.05;

std::vector<Part> three_spheres() {
  const double side = 0.07;
  const double circumradius = side / std::sqrt(3.0);
  std::vector<Part> parts;
  for (int i = 0; i < 3; ++i) {
    const double angle = M_PI / 2 + 2.0 * M_PI * i / 3.0;
    parts.push_back({"sphere_" + std::to_string(i),
                     shape(kSphereRadius, kSphereRadius, kSphereRadius, 1.0, 1.0,
                           circumradius * std::cos(angle), circumradius * std::sin(angle), 0.0)});
  }
  return parts;
}

std::vector<Part> mug() {
  Part body{"body", shape(0.04, 0.04, 0.05, 0.1, 1.0, 0.0, 0.0, 0.05)};
  // The handle's axis is an arc of radius 1/k through 2 a3 k = pi: a C whose ends, at local
  // (1/k, 0, +-1/k), point back towards the body after the half turn about z.
  const double bend_radius = 0.032;
  const double sink = 0.006;
  Part handle{"handle", shape(0.006, 0.009, M_PI * bend_radius / 2.0, 0.1, 1.0,
                              0.04 - sink + bend_radius, 0.0, 0.05)};
  handle.p.k = 1.0 / bend_radius;
  handle.p.alpha = 0.0;
  handle.p.rotation = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return {body, handle};
}

std::vector<Part> bottle() {
  Part body{"body", shape(0.036, 0.036, 0.10, 0.2, 1.0, 0.0, 0.0, 0.10)};
  Part neck{"neck", shape(0.013, 0.013, 0.045, 0.1, 1.0, 0.0, 0.0, 0.2 + 0.045 - 0.01)};
  neck.p.kx = -0.3;
  neck.p.ky = -0.3;
  return {body, neck};
}

std::vector<Part> hammer() {
  Part handle{"handle", shape(0.015, 0.011, 0.15, 0.4, 0.5, 0.0, 0.0, 0.15)};
  Part head{"head", shape(0.016, 0.016, 0.055, 0.2, 1.0, 0.0, 0.0, 0.29)};
  head.p.rotation = z_along_x();
  return {handle, head};
}

std::vector<Part> screwdriver() {
  Part handle{"handle", shape(0.016, 0.016, 0.05, 0.4, 1.0, 0.0, 0.0, 0.05)};
  Part shaft{"shaft", shape(0.004, 0.004, 0.06, 0.1, 1.0, 0.0, 0.0, 0.1 + 0.06 - 0.01)};
  return {handle, shaft};
}

std::vector<Part> spoon() {
  Part bowl{"bowl", shape(0.035, 0.022, 0.008, 1.0, 1.0, 0.0, 0.0, 0.0)};
  Part handle{"handle", shape(0.004, 0.009, 0.075, 0.3, 0.3, 0.035 + 0.075 - 0.012, 0.0, 0.002)};
  handle.p.rotation = z_along_x();
  return {bowl, handle};
}

std::vector<Part> pan() {
  Part body{"pan", shape(0.12, 0.12, 0.025, 0.1, 1.0, 0.0, 0.0, 0.025)};
  Part handle{"handle", shape(0.010, 0.014, 0.09, 0.3, 0.5, 0.12 + 0.09 - 0.015, 0.0, 0.03)};
  handle.p.rotation = z_along_x();
  return {body, handle};
}

std::vector<Part> wine_glass() {
  Part bowl{"bowl", shape(0.04, 0.04, 0.055, 0.8, 1.0, 0.0, 0.0, 0.085 + 0.055 - 0.006)};
  bowl.p.kx = -0.2;
  bowl.p.ky = -0.2;
  Part stem{"stem", shape(0.005, 0.005, 0.04, 0.1, 1.0, 0.0, 0.0, 0.045)};
  Part foot{"foot", shape(0.035, 0.035, 0.005, 0.2, 1.0, 0.0, 0.0, 0.005)};
  return {bowl, stem, foot};
}

const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries = {
      {"three_spheres_2500", "three spheres r 50 mm on a 70 mm triangle, ~2,500 vertices (thesis fig. 5.2a)", 2500, three_spheres},
      {"three_spheres_5000", "three spheres r 50 mm on a 70 mm triangle, ~5,000 vertices (thesis fig. 5.2b)", 5000, three_spheres},
      {"three_spheres_19000", "three spheres r 50 mm on a 70 mm triangle, ~19,000 vertices (thesis fig. 5.2c)", 19000, three_spheres},
      {"sphere_762", "UV sphere r 50 mm, 20 stacks x 40 slices, 762 vertices (thesis 5.2.1)", 762, nullptr},
      {"mug", "mug: cylinder body r 40 mm h 100 mm + handle bent through 180 degrees", 6000, mug},
      {"bottle", "bottle: body r 36 mm h 200 mm + tapered neck r 13 mm h 90 mm", 6000, bottle},
      {"hammer", "hammer: handle 30 x 22 x 300 mm + cylindrical head r 16 mm l 110 mm", 6000, hammer},
      {"screwdriver", "screwdriver: handle r 16 mm h 100 mm + shaft r 4 mm h 120 mm", 6000, screwdriver},
      {"spoon", "spoon: flat ellipsoid bowl 70 x 44 x 16 mm + handle 150 x 18 x 8 mm", 6000, spoon},
      {"pan", "pan: flat cylinder r 120 mm h 50 mm + handle 180 x 28 x 20 mm", 6000, pan},
      {"wine_glass", "wine glass: tapered ellipsoid bowl + stem r 5 mm h 80 mm + foot r 35 mm h 10 mm", 6000, wine_glass},
  };
  return entries;
}

const Entry& find_entry(const std::string& name) {
  for (const Entry& entry : registry()) {
    if (entry.name == name) return entry;
  }
  std::ostringstream msg;
  msg << "unknown synthetic object '" << name << "'; known objects:";
  for (const Entry& entry : registry()) msg << " " << entry.name;
  throw std::invalid_argument(msg.str());
}

}  // namespace

std::vector<std::string> list_named_objects() {
  std::vector<std::string> names;
  for (const Entry& entry : registry()) names.push_back(entry.name);
  return names;
}

std::string describe_named_object(const std::string& name) { return find_entry(name).description; }

SyntheticObject make_named_object(const std::string& name, const SyntheticObjectOptions& options) {
  const Entry& entry = find_entry(name);
  check_synthetic_object_options(options);
  if (!entry.parts) {
    // The thesis' force-closure benchmark sphere: a fixed UV mesh, one part.
    const TriangleMesh sphere = make_uv_sphere(kSphereRadius, 20, 40);
    SyntheticObject object;
    object.name = entry.name;
    object.mesh = options.noise_sigma > 0.0
                      ? TriangleMesh(add_gaussian_noise(sphere.vertices(), sphere.faces(), options.noise_sigma,
                                                        options.noise_direction, options.seed),
                                     sphere.faces())
                      : sphere;
    object.vertex_labels = Eigen::VectorXi::Zero(sphere.num_vertices());
    object.face_labels = Eigen::VectorXi::Zero(sphere.num_faces());
    object.part_names = {"sphere"};
    SuperquadricParameters p;
    p.size = Eigen::Vector3d::Constant(kSphereRadius);
    object.parts = {Superquadric(p)};
    return object;
  }
  std::vector<Superquadric> parts;
  std::vector<std::string> names;
  for (const Part& part : entry.parts()) {
    parts.emplace_back(part.p);
    names.push_back(part.name);
  }
  SyntheticObjectOptions resolved = options;
  if (resolved.target_vertices == 0) resolved.target_vertices = entry.default_vertices;
  return make_superquadric_assembly(entry.name, std::move(parts), std::move(names), resolved);
}

SyntheticObject make_named_object_at_resolution(const std::string& name, double factor,
                                                const SyntheticObjectOptions& options) {
  if (!(factor > 0.0) || !std::isfinite(factor)) {
    throw std::invalid_argument("make_named_object_at_resolution: factor must be finite and > 0, got " +
                                std::to_string(factor));
  }
  if (!find_entry(name).parts) {
    throw std::invalid_argument("make_named_object_at_resolution: " + name + " is a fixed mesh, its resolution cannot change");
  }
  const SyntheticObject base = make_named_object(name);
  const Eigen::MatrixXd& v = base.mesh.vertices();
  const Eigen::MatrixXi& f = base.mesh.faces();
  double edges = 0.0;
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    for (int k = 0; k < 3; ++k) edges += (v.row(f(i, k)) - v.row(f(i, (k + 1) % 3))).norm();
  }
  const double target = factor * base.mesh.num_vertices();
  SyntheticObjectOptions resolved = options;
  resolved.target_vertices = 0;
  resolved.cell_size = edges / (3.0 * static_cast<double>(f.rows())) / std::sqrt(factor);
  SyntheticObject object = make_named_object(name, resolved);
  for (int i = 0; i < 2 && std::abs(object.mesh.num_vertices() / target - 1.0) > 0.1; ++i) {
    resolved.cell_size *= std::sqrt(object.mesh.num_vertices() / target);
    object = make_named_object(name, resolved);
  }
  return object;
}

}  // namespace gbc
