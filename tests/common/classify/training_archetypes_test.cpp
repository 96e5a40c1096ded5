// Training archetypes and held-out objects (thesis 3.6.2, appendix B, 5.1.2).
#include "classify/training_archetypes.h"

#include <gtest/gtest.h>

#include "shapes/synthetic_object.h"

namespace gbc {
namespace {

TEST(TrainingArchetypes, TwelveTwoPartArchetypesWithReasons) {
  const std::vector<std::string> names = list_training_archetypes();
  ASSERT_EQ(names.size(), 12u);
  for (const std::string& name : names) {
    const LabelledObjectSpec s = make_training_object(name, 0, 1);
    EXPECT_EQ(s.parts.size(), 2u) << name;
    EXPECT_EQ(s.part_names.size(), 2u) << name;
    EXPECT_TRUE(s.grasped == 0 || s.grasped == 1) << name;
    EXPECT_FALSE(s.reason.empty()) << name;
  }
  EXPECT_EQ(make_training_set(72, 1).size(), 864u);
}

TEST(TrainingArchetypes, DeterministicVariantsThatDiffer) {
  const LabelledObjectSpec a = make_training_object("mug", 5, 42), b = make_training_object("mug", 5, 42);
  const LabelledObjectSpec c = make_training_object("mug", 6, 42), zero = make_training_object("mug", 0, 42);
  for (size_t i = 0; i < a.parts.size(); ++i) {
    EXPECT_EQ(a.parts[i].size(), b.parts[i].size());
    EXPECT_EQ(a.parts[i].k(), b.parts[i].k());
  }
  EXPECT_NE(a.parts[0].size(), c.parts[0].size());
  // Variant 0 is the archetype whatever the seed.
  EXPECT_EQ(zero.parts[0].size(), make_training_object("mug", 0, 7).parts[0].size());
}

TEST(TrainingArchetypes, UnknownNamesAndBadVariantsThrow) {
  EXPECT_THROW(make_training_object("teapot", 0, 1), std::invalid_argument);
  EXPECT_THROW(make_training_object("mug", -1, 1), std::invalid_argument);
  EXPECT_THROW(make_held_out_object("mug", 0, 1), std::invalid_argument);
  EXPECT_THROW(make_training_set(0, 1), std::invalid_argument);
}

TEST(TrainingArchetypes, HeldOutObjectsHaveSeveralParts) {
  const std::vector<std::string> names = list_held_out_objects();
  ASSERT_EQ(names.size(), 6u);
  for (const std::string& name : names) {
    const LabelledObjectSpec s = make_held_out_object(name, 3, 1);
    EXPECT_GE(s.parts.size(), 2u) << name;
    EXPECT_LT(s.grasped, static_cast<int>(s.parts.size())) << name;
  }
}

// Every archetype meshes into one connected watertight object (its parts touch).
TEST(TrainingArchetypes, ArchetypesMeshIntoOneComponent) {
  for (const std::string& name : list_training_archetypes()) {
    const LabelledObjectSpec s = make_training_object(name, 0, 1);
    SyntheticObjectOptions options;
    options.target_vertices = 1500;
    const SyntheticObject o = make_superquadric_assembly(name, s.parts, s.part_names, options);
    EXPECT_GT(o.mesh.num_vertices(), 500) << name;
    // Both labels present on the surface.
    EXPECT_GT((o.vertex_labels.array() == 0).count(), 20) << name;
    EXPECT_GT((o.vertex_labels.array() == 1).count(), 20) << name;
    // One connected component: Euler characteristic 2 for a closed genus-0 surface, or
    // 0 for the genus-1 ones (a handle closing a loop with the body).
    const long chi = o.mesh.num_vertices() - o.mesh.num_faces() / 2;
    EXPECT_TRUE(chi == 2 || chi == 0 || chi == -2) << name << " chi " << chi;
  }
}

}  // namespace
}  // namespace gbc
