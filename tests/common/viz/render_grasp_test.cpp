#include "viz/render_grasp.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "shapes/named_objects.h"

namespace gbc {
namespace {

int count_pixels(const std::vector<unsigned char>& bgr, bool (*keep)(int b, int g, int r)) {
  int n = 0;
  for (size_t i = 0; i + 2 < bgr.size(); i += 3) n += keep(bgr[i], bgr[i + 1], bgr[i + 2]) ? 1 : 0;
  return n;
}

TEST(RenderGrasp, DrawsTheObjectAndEveryContact) {
  const SyntheticObject mug = make_named_object("mug");
  const Eigen::MatrixXd& V = mug.mesh.vertices();
  std::vector<Contact> contacts;
  for (int i : {0, 100, 2000}) contacts.emplace_back(V.row(i).transpose(), V.row(i).transpose(), 1);
  GraspRenderOptions o;
  o.view_width = 120;
  o.height = 100;
  const std::vector<unsigned char> image = render_grasp(V, mug.mesh.faces(), mug.vertex_labels, 1, contacts, o);
  ASSERT_EQ(image.size(), 240u * 100u * 3u);
  const int background = count_pixels(image, [](int b, int g, int r) { return b == 255 && g == 255 && r == 255; });
  const int contact_red = count_pixels(image, [](int b, int g, int r) { return r > 200 && g < 40 && b < 40; });
  EXPECT_GT(background, 240 * 100 / 4) << "the object fills the frame with a margin";
  EXPECT_LT(background, 240 * 100 * 9 / 10) << "the object is drawn";
  EXPECT_GT(contact_red, 3 * 20) << "a disc per contact in each view";
  const std::vector<unsigned char> bare = render_grasp(V, mug.mesh.faces(), Eigen::VectorXi(), -1, {}, o);
  EXPECT_EQ(count_pixels(bare, [](int b, int g, int r) { return r > 200 && g < 40 && b < 40; }), 0);
}

TEST(RenderGrasp, WritesAPng) {
  const SyntheticObject mug = make_named_object("mug");
  const std::string path = (std::filesystem::path(GBC_TEST_BINARY_DIR) / "render_grasp_mug.png").string();
  std::filesystem::remove(path);
  write_grasp_png(path, mug.mesh.vertices(), mug.mesh.faces(), mug.vertex_labels, 1, {});
  EXPECT_GT(std::filesystem::file_size(path), 1000u);
  EXPECT_THROW(write_grasp_png("/nonexistent/dir/x.png", mug.mesh.vertices(), mug.mesh.faces(), mug.vertex_labels, 1, {}),
               std::runtime_error);
}

TEST(RenderGrasp, RefusesMismatchedLabels) {
  const SyntheticObject mug = make_named_object("mug");
  try {
    render_grasp(mug.mesh.vertices(), mug.mesh.faces(), Eigen::VectorXi::Zero(3), 0, {});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "render_grasp: 3 labels for " + std::to_string(mug.mesh.vertices().rows()) + " vertices");
  }
}

}  // namespace
}  // namespace gbc
