#include "shapes/named_objects.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "mesh/mass_properties.h"
#include "mesh/mesh_topology.h"

namespace gbc {
namespace {

// Objects at default options, generated once per test binary (generation dominates the time).
const SyntheticObject& default_object(const std::string& name) {
  static std::map<std::string, SyntheticObject> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, make_named_object(name)).first;
  return it->second;
}

TEST(NamedObjects, ListHasTheThesisObjects) {
  const std::vector<std::string> names = list_named_objects();
  for (const char* expected : {"three_spheres_2500", "three_spheres_5000", "three_spheres_19000", "sphere_762",
                               "mug", "bottle", "hammer", "screwdriver", "spoon", "pan", "wine_glass"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
    EXPECT_FALSE(describe_named_object(expected).empty());
  }
}

TEST(NamedObjects, EveryObjectIsWatertightSingleOutwardAndFullyLabelled) {
  const std::map<std::string, size_t> expected_parts = {
      {"three_spheres_2500", 3}, {"three_spheres_5000", 3}, {"three_spheres_19000", 3}, {"sphere_762", 1},
      {"mug", 2}, {"bottle", 2}, {"hammer", 2}, {"screwdriver", 2}, {"spoon", 2}, {"pan", 2}, {"wine_glass", 3}};
  for (const std::string& name : list_named_objects()) {
    SCOPED_TRACE(name);
    const SyntheticObject& object = default_object(name);
    EXPECT_EQ(object.name, name);
    const MeshTopology topology = analyze_topology(object.mesh.faces(), object.mesh.num_vertices());
    EXPECT_TRUE(topology.watertight);
    EXPECT_EQ(topology.non_manifold_edges, 0);
    EXPECT_EQ(topology.components, 1);
    // Genus 0, except the mug whose handle closes a loop (genus 1).
    EXPECT_EQ(topology.euler_characteristic, name == "mug" ? 0 : 2);
    const MassProperties props = compute_mass_properties(object.mesh.vertices(), object.mesh.faces());
    EXPECT_GT(props.volume, 0.0) << "wound outward";
    ASSERT_TRUE(expected_parts.count(name));
    ASSERT_EQ(object.parts.size(), expected_parts.at(name));
    ASSERT_EQ(object.part_names.size(), object.parts.size());
    ASSERT_EQ(object.vertex_labels.size(), object.mesh.num_vertices());
    ASSERT_EQ(object.face_labels.size(), object.mesh.num_faces());
    EXPECT_GE(object.vertex_labels.minCoeff(), 0);
    EXPECT_LT(object.vertex_labels.maxCoeff(), static_cast<int>(object.parts.size()));
    EXPECT_GE(object.face_labels.minCoeff(), 0);
    EXPECT_LT(object.face_labels.maxCoeff(), static_cast<int>(object.parts.size()));
    // Every part shows on the surface with a real patch, not a stray vertex.
    for (size_t part = 0; part < object.parts.size(); ++part) {
      EXPECT_GE((object.face_labels.array() == static_cast<int>(part)).count(), 100)
          << object.part_names[part];
    }
  }
}

TEST(NamedObjects, ThreeSphereFamilyHitsTheThesisResolutions) {
  for (const auto& [name, count] : std::map<std::string, int>{
           {"three_spheres_2500", 2500}, {"three_spheres_5000", 5000}, {"three_spheres_19000", 19000}}) {
    EXPECT_NEAR(default_object(name).mesh.num_vertices(), count, 0.1 * count) << name;
  }
  SyntheticObjectOptions options;
  options.target_vertices = 1000;
  EXPECT_NEAR(make_named_object("three_spheres_2500", options).mesh.num_vertices(), 1000, 100);
}

TEST(NamedObjects, ThesisSphereHasExactly762Vertices) {
  const SyntheticObject& sphere = default_object("sphere_762");
  EXPECT_EQ(sphere.mesh.num_vertices(), 762);
  EXPECT_EQ(sphere.mesh.num_faces(), 1520);
  EXPECT_TRUE((sphere.vertex_labels.array() == 0).all());
  const double r = sphere.parts[0].size().x();
  for (int v = 0; v < 762; ++v) EXPECT_NEAR(sphere.mesh.vertices().row(v).norm(), r, 1e-12);
}

TEST(NamedObjects, DimensionsAreRealistic) {
  // Bounding boxes in metres, from the documented dimensions.
  struct Box {
    const char* name;
    Eigen::Vector3d size;
  };
  for (const Box& box : {Box{"mug", {0.04 + 0.066 + 0.006, 0.08, 0.10}}, Box{"bottle", {0.072, 0.072, 0.28}},
                         Box{"hammer", {0.11, 0.032, 0.306}}, Box{"screwdriver", {0.032, 0.032, 0.21}},
                         Box{"spoon", {0.208, 0.044, 0.016}}, Box{"pan", {0.12 + 0.285, 0.24, 0.05}},
                         Box{"wine_glass", {0.083, 0.083, 0.189}}}) {
    const SyntheticObject& object = default_object(box.name);
    const Eigen::Vector3d size =
        object.mesh.vertices().colwise().maxCoeff() - object.mesh.vertices().colwise().minCoeff();
    EXPECT_LT((size - box.size).cwiseAbs().maxCoeff(), 0.005) << box.name << ": " << size.transpose();
  }
}

TEST(NamedObjects, GenerationIsDeterministic) {
  const SyntheticObject& a = default_object("hammer");
  const SyntheticObject b = make_named_object("hammer");
  EXPECT_EQ(a.mesh.vertices(), b.mesh.vertices());
  EXPECT_EQ(a.mesh.faces(), b.mesh.faces());
  EXPECT_EQ(a.vertex_labels, b.vertex_labels);
}

// The mug's thin handle caps the cell, so target_vertices cannot halve it; the cell size can.
TEST(NamedObjects, AtResolutionHalvesAndDoublesEvenWithThinParts) {
  const int n = default_object("mug").mesh.num_vertices();
  for (double factor : {0.5, 2.0}) {
    const SyntheticObject o = make_named_object_at_resolution("mug", factor);
    EXPECT_NEAR(o.mesh.num_vertices(), factor * n, 0.1 * factor * n) << factor;
    EXPECT_EQ(o.part_names, default_object("mug").part_names);
  }
  try {
    make_named_object_at_resolution("sphere_762", 0.5);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sphere_762 is a fixed mesh"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_named_object_at_resolution("mug", 0.0), std::invalid_argument);
}

TEST(NamedObjects, UnknownNameListsTheKnownOnes) {
  try {
    make_named_object("teapot");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'teapot'"), std::string::npos) << message;
    EXPECT_NE(message.find("mug"), std::string::npos) << message;
    EXPECT_NE(message.find("wine_glass"), std::string::npos) << message;
  }
  SyntheticObjectOptions bad;
  bad.noise_sigma = -1.0;
  EXPECT_THROW(make_named_object("mug", bad), std::invalid_argument);
}

}  // namespace
}  // namespace gbc
