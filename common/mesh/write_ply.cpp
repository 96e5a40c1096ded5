#include "mesh/write_ply.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace gbc {
namespace {

template <typename T>
void put(std::vector<char>& buffer, T value) {
  const char* bytes = reinterpret_cast<const char*>(&value);
  buffer.insert(buffer.end(), bytes, bytes + sizeof(T));  // x86-64 and arm64: little-endian
}

}  // namespace

Eigen::Matrix<unsigned char, 3, 1> label_colour(int label) {
  if (label < 0) return {128, 128, 128};
  // Golden-angle hue steps keep consecutive labels far apart on the colour wheel.
  const double hue = std::fmod(label * 137.50776405, 360.0) / 60.0;
  const double saturation = 0.75, value = 0.95;
  const double c = value * saturation;
  const double x = c * (1.0 - std::abs(std::fmod(hue, 2.0) - 1.0));
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue)) {
    case 0: r = c; g = x; break;
    case 1: r = x; g = c; break;
    case 2: g = c; b = x; break;
    case 3: g = x; b = c; break;
    case 4: r = x; b = c; break;
    default: r = c; b = x; break;
  }
  const double m = value - c;
  auto byte = [m](double channel) { return static_cast<unsigned char>(255.0 * (channel + m) + 0.5); };
  return {byte(r), byte(g), byte(b)};
}

void write_ply(const std::string& path, const Eigen::Ref<const Eigen::MatrixXd>& vertices,
               const Eigen::Ref<const Eigen::MatrixXi>& faces,
               const Eigen::Ref<const Eigen::VectorXi>& vertex_labels,
               const Eigen::Ref<const Eigen::VectorXi>& face_labels,
               const Eigen::Ref<const Eigen::MatrixXd>& normals, const PlyWriteOptions& options) {
  const Eigen::Index nv = vertices.rows(), nf = faces.rows();
  if (vertex_labels.size() != 0 && vertex_labels.size() != nv) {
    std::ostringstream msg;
    msg << "write_ply: " << vertex_labels.size() << " vertex labels for " << nv << " vertices";
    throw std::invalid_argument(msg.str());
  }
  if (face_labels.size() != 0 && face_labels.size() != nf) {
    std::ostringstream msg;
    msg << "write_ply: " << face_labels.size() << " face labels for " << nf << " faces";
    throw std::invalid_argument(msg.str());
  }
  if (normals.size() != 0 && (normals.rows() != nv || normals.cols() != 3)) {
    std::ostringstream msg;
    msg << "write_ply: normals are " << normals.rows() << " x " << normals.cols() << " for " << nv
        << " vertices";
    throw std::invalid_argument(msg.str());
  }
  const bool has_vlabels = vertex_labels.size() != 0, has_flabels = face_labels.size() != 0;
  const bool has_normals = normals.size() != 0;
  const bool vcolour = options.colour_by_label && has_vlabels;
  const bool fcolour = options.colour_by_label && has_flabels;

  std::ostringstream header;
  header << "ply\nformat " << (options.binary ? "binary_little_endian" : "ascii") << " 1.0\n"
         << "comment written by gbc\n"
         << "element vertex " << nv << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (has_normals) header << "property float nx\nproperty float ny\nproperty float nz\n";
  if (has_vlabels) header << "property int label\n";
  if (vcolour) header << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  header << "element face " << nf << "\nproperty list uchar int vertex_indices\n";
  if (has_flabels) header << "property int label\n";
  if (fcolour) header << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  header << "end_header\n";

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw std::runtime_error("write_ply: cannot open " + path + " for writing: " +
                             std::strerror(errno));
  }
  out << header.str();
  if (options.binary) {
    std::vector<char> buffer;
    buffer.reserve(static_cast<size_t>(nv) * 31 + static_cast<size_t>(nf) * 20);
    for (Eigen::Index i = 0; i < nv; ++i) {
      for (int c = 0; c < 3; ++c) put(buffer, static_cast<float>(vertices(i, c) * options.scale));
      if (has_normals)
        for (int c = 0; c < 3; ++c) put(buffer, static_cast<float>(normals(i, c)));
      if (has_vlabels) put(buffer, static_cast<int32_t>(vertex_labels(i)));
      if (vcolour)
        for (unsigned char byte : label_colour(vertex_labels(i))) put(buffer, byte);
    }
    for (Eigen::Index f = 0; f < nf; ++f) {
      put(buffer, static_cast<unsigned char>(3));
      for (int c = 0; c < 3; ++c) put(buffer, static_cast<int32_t>(faces(f, c)));
      if (has_flabels) put(buffer, static_cast<int32_t>(face_labels(f)));
      if (fcolour)
        for (unsigned char byte : label_colour(face_labels(f))) put(buffer, byte);
    }
    out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  } else {
    out.precision(9);
    for (Eigen::Index i = 0; i < nv; ++i) {
      out << vertices(i, 0) * options.scale << ' ' << vertices(i, 1) * options.scale << ' '
          << vertices(i, 2) * options.scale;
      if (has_normals) out << ' ' << normals(i, 0) << ' ' << normals(i, 1) << ' ' << normals(i, 2);
      if (has_vlabels) out << ' ' << vertex_labels(i);
      if (vcolour) {
        const auto rgb = label_colour(vertex_labels(i));
        out << ' ' << int(rgb(0)) << ' ' << int(rgb(1)) << ' ' << int(rgb(2));
      }
      out << '\n';
    }
    for (Eigen::Index f = 0; f < nf; ++f) {
      out << "3 " << faces(f, 0) << ' ' << faces(f, 1) << ' ' << faces(f, 2);
      if (has_flabels) out << ' ' << face_labels(f);
      if (fcolour) {
        const auto rgb = label_colour(face_labels(f));
        out << ' ' << int(rgb(0)) << ' ' << int(rgb(1)) << ' ' << int(rgb(2));
      }
      out << '\n';
    }
  }
  out.flush();
  if (!out) {
    throw std::runtime_error("write_ply: writing " + path + " failed: " + std::strerror(errno));
  }
}

}  // namespace gbc
