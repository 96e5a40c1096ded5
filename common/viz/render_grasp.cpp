#include "viz/render_grasp.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "mesh/write_ply.h"

namespace gbc {

namespace {

struct View {
  Eigen::Vector3d right, up, toward;  // screen x, screen y, into the screen
};

View make_view(double azimuth, double elevation) {
  // The camera sits at (azimuth, elevation) on a sphere and looks at the object.
  const Eigen::Vector3d eye(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                            std::sin(elevation));
  View v;
  v.toward = -eye;
  v.right = Eigen::Vector3d::UnitZ().cross(eye).normalized();
  v.up = eye.cross(v.right);
  return v;
}

void draw_view(cv::Mat& image, int x0, int width, int height, const View& view, const Eigen::MatrixXd& V,
               const Eigen::MatrixXi& F, const Eigen::VectorXi& labels, int handle, const std::vector<Contact>& contacts,
               const GraspRenderOptions& options) {
  // Orthographic projection fitted to the view with a margin.
  Eigen::MatrixXd P(V.rows(), 3);
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const Eigen::Vector3d p = V.row(i).transpose();
    P.row(i) << view.right.dot(p), view.up.dot(p), view.toward.dot(p);
  }
  const Eigen::Vector2d lo = P.leftCols(2).colwise().minCoeff().transpose();
  const Eigen::Vector2d hi = P.leftCols(2).colwise().maxCoeff().transpose();
  const double span = std::max((hi - lo).maxCoeff(), 1e-12);
  const double scale = 0.85 * std::min(width, height) / span;
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  const auto to_pixel = [&](double x, double y) {
    return cv::Point(static_cast<int>(std::lround(x0 + width / 2.0 + scale * (x - mid(0)))),
                     static_cast<int>(std::lround(height / 2.0 - scale * (y - mid(1)))));
  };
  // Painter's order: farthest triangles first; back faces culled.
  std::vector<int> order;
  std::vector<double> depth(static_cast<size_t>(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.dot(view.toward) >= 0) continue;
    depth[static_cast<size_t>(f)] = (P(F(f, 0), 2) + P(F(f, 1), 2) + P(F(f, 2), 2)) / 3.0;
    order.push_back(static_cast<int>(f));
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) { return depth[static_cast<size_t>(a)] > depth[static_cast<size_t>(b)]; });
  const Eigen::Vector3d light = (-view.toward + 0.6 * view.up + 0.3 * view.right).normalized();
  for (int f : order) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    const double shade = 0.35 + 0.65 * std::max(0.0, n.dot(light));
    Eigen::Vector3d rgb(0.75, 0.75, 0.75);
    if (labels.size() == V.rows()) {
      const int label = labels(F(f, 0));
      const Eigen::Matrix<unsigned char, 3, 1> colour = label_colour(label);
      rgb = colour.cast<double>() / 255.0;
      if (handle >= 0) rgb = label == handle ? Eigen::Vector3d(rgb.cwiseMax(0.35)) : Eigen::Vector3d(0.45 * rgb + Eigen::Vector3d::Constant(0.3));
    }
    const cv::Point corners[3] = {to_pixel(P(F(f, 0), 0), P(F(f, 0), 1)), to_pixel(P(F(f, 1), 0), P(F(f, 1), 1)),
                                  to_pixel(P(F(f, 2), 0), P(F(f, 2), 1))};
    const cv::Scalar bgr(255 * shade * rgb(2), 255 * shade * rgb(1), 255 * shade * rgb(0));
    cv::fillConvexPoly(image, corners, 3, bgr, cv::LINE_AA);
  }
  const double diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  for (size_t i = 0; i < contacts.size(); ++i) {
    const Eigen::Vector3d p = contacts[i].position();
    const Eigen::Vector3d q = p + options.normal_length * diagonal * contacts[i].normal();
    const cv::Point pp = to_pixel(view.right.dot(p), view.up.dot(p));
    const cv::Point qq = to_pixel(view.right.dot(q), view.up.dot(q));
    cv::line(image, pp, qq, cv::Scalar(0, 0, 160), 2, cv::LINE_AA);
    cv::circle(image, pp, options.contact_radius, cv::Scalar(0, 0, 230), cv::FILLED, cv::LINE_AA);
    cv::putText(image, std::to_string(i), qq + cv::Point(3, -3), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 120), 1,
                cv::LINE_AA);
  }
}

}  // namespace

std::vector<unsigned char> render_grasp(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                        const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                        const Eigen::Ref<const Eigen::VectorXi>& vertex_labels, int handle,
                                        const std::vector<Contact>& contacts, const GraspRenderOptions& options) {
  if (vertices.cols() != 3 || faces.cols() != 3 || vertices.rows() == 0) {
    throw std::invalid_argument("render_grasp: vertices must be #V x 3 (#V > 0) and faces #F x 3");
  }
  if (vertex_labels.size() != 0 && vertex_labels.size() != vertices.rows()) {
    throw std::invalid_argument("render_grasp: " + std::to_string(vertex_labels.size()) + " labels for " +
                                std::to_string(vertices.rows()) + " vertices");
  }
  if (faces.size() > 0 && (faces.minCoeff() < 0 || faces.maxCoeff() >= vertices.rows())) {
    throw std::invalid_argument("render_grasp: a face index is outside [0, " + std::to_string(vertices.rows()) + ")");
  }
  if (options.view_width < 16 || options.height < 16) {
    throw std::invalid_argument("render_grasp: views must be at least 16 x 16 pixels, got " +
                                std::to_string(options.view_width) + " x " + std::to_string(options.height));
  }
  cv::Mat image(options.height, 2 * options.view_width, CV_8UC3, cv::Scalar(255, 255, 255));
  const Eigen::MatrixXd V = vertices;
  const Eigen::MatrixXi F = faces;
  const Eigen::VectorXi L = vertex_labels;
  draw_view(image, 0, options.view_width, options.height, make_view(options.azimuth, options.elevation), V, F, L,
            handle, contacts, options);
  draw_view(image, options.view_width, options.view_width, options.height,
            make_view(options.azimuth + M_PI / 2, options.elevation), V, F, L, handle, contacts, options);
  return std::vector<unsigned char>(image.data, image.data + image.total() * image.elemSize());
}

void write_grasp_png(const std::string& path, const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                     const Eigen::Ref<const Eigen::MatrixXi>& faces, const Eigen::Ref<const Eigen::VectorXi>& vertex_labels,
                     int handle, const std::vector<Contact>& contacts, const GraspRenderOptions& options) {
  std::vector<unsigned char> pixels = render_grasp(vertices, faces, vertex_labels, handle, contacts, options);
  const cv::Mat image(options.height, 2 * options.view_width, CV_8UC3, pixels.data());
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write the PNG '" + path + "': " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write the PNG '" + path + "'");
}

}  // namespace gbc
