#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "grasp/contact.h"

namespace gbc {

/// What render_grasp draws and how large.
struct GraspRenderOptions {
  int view_width = 480;        ///< pixels per view (the image holds two views side by side)
  int height = 480;            ///< pixels
  double elevation = 0.5;      ///< rad, both views look down on the object by this angle
  double azimuth = -0.8;       ///< rad, about z, of the first view; the second is 90 degrees on
  double normal_length = 0.12; ///< drawn contact normals, as a fraction of the bounding-box diagonal
  int contact_radius = 6;      ///< pixels
};

/// An image of a grasp: the mesh flat-shaded (painter's order, back faces culled) in two
/// orthographic views, parts coloured by label (label_colour of write_ply.h; the handle drawn
/// brighter, others dimmed) or grey without labels, each contact a red disc with its outward
/// normal. For people looking at results, not for measurement.
/// @param vertices #V x 3, m.  @param faces #F x 3.
/// @param vertex_labels #V part labels, or empty for none.  @param handle the handle's label, or -1.
/// @param contacts the fingertips (metres, same frame).
/// @return a BGR image, rows x cols x 3 bytes, row-major (rows = options.height, cols = 2 view_width).
/// @throws std::invalid_argument on malformed arrays or sizes below 16 pixels.
std::vector<unsigned char> render_grasp(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                        const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                        const Eigen::Ref<const Eigen::VectorXi>& vertex_labels, int handle,
                                        const std::vector<Contact>& contacts, const GraspRenderOptions& options = {});

/// render_grasp written as a PNG file.
/// @throws std::runtime_error naming the path when it cannot be written; as render_grasp.
void write_grasp_png(const std::string& path, const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                     const Eigen::Ref<const Eigen::MatrixXi>& faces, const Eigen::Ref<const Eigen::VectorXi>& vertex_labels,
                     int handle, const std::vector<Contact>& contacts, const GraspRenderOptions& options = {});

}  // namespace gbc
