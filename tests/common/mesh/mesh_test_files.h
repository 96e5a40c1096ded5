#pragma once

// Helpers shared by the mesh intake tests: a scratch directory and writers of small meshes in
// every accepted format.

#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace gbc::testing {

// A fresh directory under the test binary dir, removed at the end of the test.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::path(GBC_TEST_BINARY_DIR) /
              ("scratch-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string p = file(name);
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }

 private:
  std::filesystem::path path_;
};

// Axis-aligned cube [x0, x0 + s]^3 with 12 triangles wound counter-clockwise seen from outside.
inline void cube(Eigen::MatrixXd& V, Eigen::MatrixXi& F, const Eigen::Vector3d& origin = {1, 2, 3},
                 double s = 1.0) {
  V.resize(8, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  V *= s;
  V.rowwise() += origin.transpose();
  F.resize(12, 3);
  F << 0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 2, 3, 7, 2, 7, 6, 1, 2, 6, 1, 6, 5, 0,
      4, 7, 0, 7, 3;
}

inline std::string obj_text(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::ostringstream o;
  o.precision(17);
  for (Eigen::Index i = 0; i < V.rows(); ++i) o << "v " << V(i, 0) << " " << V(i, 1) << " " << V(i, 2) << "\n";
  for (Eigen::Index f = 0; f < F.rows(); ++f) o << "f " << F(f, 0) + 1 << " " << F(f, 1) + 1 << " " << F(f, 2) + 1 << "\n";
  return o.str();
}

inline std::string off_text(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::ostringstream o;
  o.precision(17);
  o << "OFF\n" << V.rows() << " " << F.rows() << " 0\n";
  for (Eigen::Index i = 0; i < V.rows(); ++i) o << V(i, 0) << " " << V(i, 1) << " " << V(i, 2) << "\n";
  for (Eigen::Index f = 0; f < F.rows(); ++f) o << "3 " << F(f, 0) << " " << F(f, 1) << " " << F(f, 2) << "\n";
  return o.str();
}

inline std::string ply_header(const char* format, long long nv, long long nf, const std::string& comment = "") {
  std::ostringstream o;
  o << "ply\nformat " << format << " 1.0\n" << comment << "element vertex " << nv
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << nf
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  return o.str();
}

inline std::string ply_ascii(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const std::string& comment = "") {
  std::ostringstream o;
  o.precision(9);
  o << ply_header("ascii", V.rows(), F.rows(), comment);
  for (Eigen::Index i = 0; i < V.rows(); ++i) o << V(i, 0) << " " << V(i, 1) << " " << V(i, 2) << "\n";
  for (Eigen::Index f = 0; f < F.rows(); ++f) o << "3 " << F(f, 0) << " " << F(f, 1) << " " << F(f, 2) << "\n";
  return o.str();
}

template <typename T>
void put(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  s.append(b, sizeof(T));
}

inline std::string ply_binary(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::string s = ply_header("binary_little_endian", V.rows(), F.rows());
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    for (int c = 0; c < 3; ++c) put<float>(s, static_cast<float>(V(i, c)));
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    put<std::uint8_t>(s, 3);
    for (int c = 0; c < 3; ++c) put<std::int32_t>(s, F(f, c));
  }
  return s;
}

inline std::string stl_ascii(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::ostringstream o;
  o.precision(9);
  o << "solid cube\n";
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    o << " facet normal 0 0 0\n  outer loop\n";
    for (int c = 0; c < 3; ++c) o << "   vertex " << V(F(f, c), 0) << " " << V(F(f, c), 1) << " " << V(F(f, c), 2) << "\n";
    o << "  endloop\n endfacet\n";
  }
  o << "endsolid cube\n";
  return o.str();
}

// Binary STL; `declared` overrides the triangle count in the header when >= 0.
inline std::string stl_binary(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, long long declared = -1) {
  std::string s(80, ' ');
  s.replace(0, 11, "solid cube ");  // SolidWorks-style header starting with "solid"
  put<std::uint32_t>(s, static_cast<std::uint32_t>(declared >= 0 ? declared : F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) put<float>(s, 0.0f);
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 3; ++c) put<float>(s, static_cast<float>(V(F(f, k), c)));
    }
    put<std::uint16_t>(s, 0);
  }
  return s;
}

}  // namespace gbc::testing
