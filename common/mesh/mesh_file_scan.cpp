#include "mesh/mesh_file_scan.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "mesh/mesh_intake_error.h"

namespace gbc {
namespace {

[[noreturn]] void fail(MeshErrorCode code, const std::string& path, const std::string& cause) {
  throw MeshIntakeError(code, path, "Cannot load mesh " + path + ": " + cause + ".");
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string extension_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return lower(path.substr(dot + 1));
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// Splits a line into whitespace-separated tokens (views into the line).
void tokenize(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
}

bool parse_double(std::string_view t, double& out) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);  // from_chars refuses a leading '+'
  const auto res = std::from_chars(t.data(), t.data() + t.size(), out);
  return res.ec == std::errc() && res.ptr == t.data() + t.size();
}

bool parse_int(std::string_view t, long long& out) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  const auto res = std::from_chars(t.data(), t.data() + t.size(), out);
  return res.ec == std::errc() && res.ptr == t.data() + t.size();
}

std::string quoted(std::string_view t) {
  std::string s(t.substr(0, 40));
  if (t.size() > 40) s += "...";
  return "'" + s + "'";
}

// Reads lines one at a time, tracking the 1-based line number.
class LineReader {
 public:
  explicit LineReader(std::string_view bytes, size_t offset = 0) : bytes_(bytes), pos_(offset) {}
  bool next(std::string_view& line) {
    if (pos_ >= bytes_.size()) return false;
    const size_t end = bytes_.find('\n', pos_);
    const size_t stop = end == std::string_view::npos ? bytes_.size() : end;
    line = bytes_.substr(pos_, stop - pos_);
    pos_ = stop + 1;
    ++number_;
    return true;
  }
  long long number() const { return number_; }

 private:
  std::string_view bytes_;
  size_t pos_;
  long long number_ = 0;
};

// A comment that states a length unit ("length unit = millimeters"), if it does.
void detect_unit(std::string_view comment, MeshFileScan& scan) {
  if (scan.declared_unit != LengthUnit::kAuto) return;
  const std::string c = lower(comment);
  if (c.find("unit") == std::string::npos) return;
  std::vector<std::string_view> words;
  std::string spaced = c;
  for (char& ch : spaced) {
    if (!std::isalpha(static_cast<unsigned char>(ch))) ch = ' ';
  }
  tokenize(spaced, words);
  for (const std::string_view w : words) {
    if (w.rfind("millimet", 0) == 0 || w == "mm") {
      scan.declared_unit = LengthUnit::kMillimetre;
    } else if (w.rfind("metre", 0) == 0 || w.rfind("meter", 0) == 0 || w == "m") {
      scan.declared_unit = LengthUnit::kMetre;
    } else {
      continue;
    }
    std::string text(comment);
    while (!text.empty() && is_space(text.back())) text.pop_back();
    scan.unit_statement = text;
    return;
  }
}

void check_limits(const std::string& path, const char* what, long long count, long long limit,
                  const char* option) {
  if (count > limit) {
    std::ostringstream msg;
    msg << "it has " << count << " " << what << ", more than the limit of " << limit << " ("
        << option << ")";
    fail(MeshErrorCode::kTooLarge, path, msg.str());
  }
}

// ---------------------------------------------------------------- OBJ
void scan_obj(const std::string& path, std::string_view bytes, const MeshFileLimits& limits,
              MeshFileScan& scan) {
  LineReader lines(bytes);
  std::string_view line;
  std::vector<std::string_view> tok;
  long long nv = 0, nf = 0, max_ref = 0, max_ref_line = 0;
  while (lines.next(line)) {
    tokenize(line, tok);
    if (tok.empty()) continue;
    if (tok[0][0] == '#') {
      detect_unit(line, scan);
      continue;
    }
    if (tok[0] == "v") {
      if (tok.size() < 4) {
        fail(MeshErrorCode::kMalformed, path,
             "line " + std::to_string(lines.number()) + " has a vertex with " +
                 std::to_string(tok.size() - 1) + " coordinates instead of 3");
      }
      for (int k = 1; k <= 3; ++k) {
        double x = 0.0;
        if (!parse_double(tok[k], x)) {
          fail(MeshErrorCode::kMalformed, path,
               "line " + std::to_string(lines.number()) + " has the vertex coordinate " +
                   quoted(tok[k]) + ", which is not a number");
        }
        if (!std::isfinite(x)) {
          fail(MeshErrorCode::kNonFiniteCoordinates, path,
               "vertex " + std::to_string(nv + 1) + " on line " + std::to_string(lines.number()) +
                   " has the non-finite coordinate " + quoted(tok[k]));
        }
      }
      ++nv;
      check_limits(path, "vertices", nv, limits.max_vertices, "max_vertices");
    } else if (tok[0] == "f") {
      if (tok.size() < 4) {
        fail(MeshErrorCode::kMalformed, path,
             "line " + std::to_string(lines.number()) + " has a face with " +
                 std::to_string(tok.size() - 1) + " vertex references, fewer than the 3 a face needs");
      }
      for (size_t k = 1; k < tok.size(); ++k) {
        const std::string_view ref = tok[k].substr(0, tok[k].find('/'));
        long long idx = 0;
        if (!parse_int(ref, idx)) {
          fail(MeshErrorCode::kMalformed, path,
               "line " + std::to_string(lines.number()) + " has the face vertex reference " +
                   quoted(tok[k]) + ", which is not an integer");
        }
        const long long resolved = idx < 0 ? nv + idx + 1 : idx;  // 1-based; negative is relative
        if (idx == 0 || resolved < 1) {
          fail(MeshErrorCode::kIndexOutOfRange, path,
               "the face on line " + std::to_string(lines.number()) + " refers to vertex " +
                   std::to_string(idx) + ", which does not exist (" + std::to_string(nv) +
                   " vertices are defined before it; OBJ indices start at 1)");
        }
        if (resolved > max_ref) {
          max_ref = resolved;
          max_ref_line = lines.number();
        }
      }
      ++nf;
      check_limits(path, "faces", nf, limits.max_faces, "max_faces");
    }
  }
  if (max_ref > nv) {
    fail(MeshErrorCode::kIndexOutOfRange, path,
         "the face on line " + std::to_string(max_ref_line) + " refers to vertex " +
             std::to_string(max_ref) + " but the file defines only " + std::to_string(nv) +
             " vertices");
  }
  if (nf == 0) {
    fail(MeshErrorCode::kNoTriangles, path,
         "it defines " + std::to_string(nv) + " vertices but no face");
  }
  scan.vertices = nv;
  scan.faces = nf;
}

// ---------------------------------------------------------------- OFF
void scan_off(const std::string& path, std::string_view bytes, const MeshFileLimits& limits,
              MeshFileScan& scan) {
  LineReader lines(bytes);
  std::string_view line;
  std::vector<std::string_view> tok;
  // Next line with content, comments stripped (and checked for a unit statement).
  auto next_data = [&](std::vector<std::string_view>& out) {
    while (lines.next(line)) {
      const size_t hash = line.find('#');
      if (hash != std::string_view::npos) {
        detect_unit(line.substr(hash), scan);
        line = line.substr(0, hash);
      }
      tokenize(line, out);
      if (!out.empty()) return true;
    }
    return false;
  };
  if (!next_data(tok)) fail(MeshErrorCode::kEmptyFile, path, "it holds only comments");
  const std::string keyword = lower(tok[0]);
  if (keyword.find("4") != std::string::npos || keyword.rfind("n", 0) == 0 ||
      (tok.size() > 1 && lower(tok[1]) == "binary")) {
    fail(MeshErrorCode::kMalformed, path,
         "the OFF variant " + quoted(line) + " (binary or not 3-D) is not supported");
  }
  std::vector<std::string_view> counts(tok.begin() + 1, tok.end());
  if (counts.empty() && !next_data(counts)) {
    fail(MeshErrorCode::kMalformed, path, "it ends before the vertex and face counts");
  }
  long long nv = -1, nf = -1;
  if (counts.size() < 2 || !parse_int(counts[0], nv) || !parse_int(counts[1], nf) || nv < 0 || nf < 0) {
    fail(MeshErrorCode::kMalformed, path,
         "line " + std::to_string(lines.number()) + " should hold the vertex and face counts but reads " +
             quoted(line));
  }
  // Each vertex needs 3 numbers and each face at least 4, every number at least 2 bytes.
  const long long available = static_cast<long long>(bytes.size());
  const bool fits = nv <= available && nf <= available && (3 * nv + 4 * nf) * 2 - 1 <= available;
  if (!fits) {
    std::ostringstream msg;
    msg << "its header declares " << nv << " vertices and " << nf
        << " faces, more than its " << available << " bytes can hold";
    fail(MeshErrorCode::kHeaderCountsExceedFile, path, msg.str());
  }
  check_limits(path, "vertices", nv, limits.max_vertices, "max_vertices");
  check_limits(path, "faces", nf, limits.max_faces, "max_faces");
  for (long long i = 0; i < nv; ++i) {
    if (!next_data(tok)) {
      fail(MeshErrorCode::kHeaderCountsExceedFile, path,
           "its header declares " + std::to_string(nv) + " vertices but the file ends after " +
               std::to_string(i));
    }
    if (tok.size() < 3) {
      fail(MeshErrorCode::kMalformed, path,
           "line " + std::to_string(lines.number()) + " has a vertex with " +
               std::to_string(tok.size()) + " coordinates instead of 3");
    }
    for (int k = 0; k < 3; ++k) {
      double x = 0.0;
      if (!parse_double(tok[k], x)) {
        fail(MeshErrorCode::kMalformed, path,
             "line " + std::to_string(lines.number()) + " has the vertex coordinate " +
                 quoted(tok[k]) + ", which is not a number");
      }
      if (!std::isfinite(x)) {
        fail(MeshErrorCode::kNonFiniteCoordinates, path,
             "vertex " + std::to_string(i) + " on line " + std::to_string(lines.number()) +
                 " has the non-finite coordinate " + quoted(tok[k]));
      }
    }
  }
  for (long long i = 0; i < nf; ++i) {
    if (!next_data(tok)) {
      fail(MeshErrorCode::kHeaderCountsExceedFile, path,
           "its header declares " + std::to_string(nf) + " faces but the file ends after " +
               std::to_string(i));
    }
    long long k = 0;
    if (!parse_int(tok[0], k) || k < 3 || static_cast<long long>(tok.size()) < k + 1) {
      fail(MeshErrorCode::kMalformed, path,
           "line " + std::to_string(lines.number()) + " should be a face (a count of at least 3, then that many indices) but reads " +
               quoted(line));
    }
    for (long long j = 1; j <= k; ++j) {
      long long idx = 0;
      if (!parse_int(tok[j], idx)) {
        fail(MeshErrorCode::kMalformed, path,
             "line " + std::to_string(lines.number()) + " has the face index " + quoted(tok[j]) +
                 ", which is not an integer");
      }
      if (idx < 0 || idx >= nv) {
        fail(MeshErrorCode::kIndexOutOfRange, path,
             "face " + std::to_string(i) + " on line " + std::to_string(lines.number()) +
                 " refers to vertex " + std::to_string(idx) + ", outside [0, " + std::to_string(nv) + ")");
      }
    }
  }
  if (nf == 0) fail(MeshErrorCode::kNoTriangles, path, "its header declares 0 faces");
  scan.vertices = nv;
  scan.faces = nf;
}

// ---------------------------------------------------------------- PLY
enum PlyType { kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32, kFloat32, kFloat64, kBadType };

PlyType ply_type(std::string_view t) {
  if (t == "char" || t == "int8") return kInt8;
  if (t == "uchar" || t == "uint8") return kUInt8;
  if (t == "short" || t == "int16") return kInt16;
  if (t == "ushort" || t == "uint16") return kUInt16;
  if (t == "int" || t == "int32") return kInt32;
  if (t == "uint" || t == "uint32") return kUInt32;
  if (t == "float" || t == "float32") return kFloat32;
  if (t == "double" || t == "float64") return kFloat64;
  return kBadType;
}

int ply_size(PlyType t) {
  static const int sizes[] = {1, 1, 2, 2, 4, 4, 4, 8, 0};
  return sizes[t];
}

struct PlyProperty {
  std::string name;
  PlyType type = kBadType;        // item type
  PlyType count_type = kBadType;  // list length type; kBadType for a scalar
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> props;
};

// What separates ascii PLY values as assimp 5.2's PLY parser reads them: spaces and tabs within a
// line, CR / LF between lines. Another control character (a vertical tab, a form feed, which
// assimp takes for part of a token or for a line end) is read as part of a value here, so the
// file is refused instead of read differently (fuzz_mesh_ply: "\v\v3 0 3 2" aborted assimp).
bool is_ply_separator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// Reads PLY values in either encoding; returns false at the end of the data.
class PlyValues {
 public:
  PlyValues(std::string_view data, bool ascii, bool big_endian)
      : data_(data), ascii_(ascii), big_endian_(big_endian) {}

  // Reads one value of type `t`; `ok` is false when the token does not parse.
  bool next(PlyType t, double& value, bool& ok, std::string_view& token) {
    ok = true;
    if (ascii_) {
      while (pos_ < data_.size() && is_ply_separator(data_[pos_])) ++pos_;
      if (pos_ >= data_.size()) return false;
      const size_t start = pos_;
      while (pos_ < data_.size() && !is_ply_separator(data_[pos_])) ++pos_;
      token = data_.substr(start, pos_ - start);
      ok = parse_double(token, value);
      return true;
    }
    const int n = ply_size(t);
    if (pos_ + static_cast<size_t>(n) > data_.size()) return false;
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, static_cast<size_t>(n));
    pos_ += static_cast<size_t>(n);
    if (big_endian_) std::reverse(b, b + n);
    switch (t) {
      case kInt8: { std::int8_t v; std::memcpy(&v, b, 1); value = v; break; }
      case kUInt8: value = b[0]; break;
      case kInt16: { std::int16_t v; std::memcpy(&v, b, 2); value = v; break; }
      case kUInt16: { std::uint16_t v; std::memcpy(&v, b, 2); value = v; break; }
      case kInt32: { std::int32_t v; std::memcpy(&v, b, 4); value = v; break; }
      case kUInt32: { std::uint32_t v; std::memcpy(&v, b, 4); value = v; break; }
      case kFloat32: { float v; std::memcpy(&v, b, 4); value = v; break; }
      case kFloat64: { double v; std::memcpy(&v, b, 8); value = v; break; }
      case kBadType: value = 0.0; break;
    }
    return true;
  }
  // Skips `count` binary values of type `t` at once (false if they run past the end).
  bool skip_binary(PlyType t, long long count) {
    const long long bytes = count * ply_size(t);
    if (bytes < 0 || static_cast<unsigned long long>(bytes) > data_.size() - pos_) return false;
    pos_ += static_cast<size_t>(bytes);
    return true;
  }
  bool ascii() const { return ascii_; }
  // Ascii PLY holds one element per line, and importers parse it line by line (assimp 5.2 aborts
  // in an ai_assert on a face split over lines: fuzz_mesh_ply). begin_record skips to the next
  // value (blank lines between records are tolerated); end_record is true when the record ended
  // on the line it began on, with nothing but spaces after it. Binary: always true.
  void begin_record() {
    if (!ascii_) return;
    while (pos_ < data_.size() && is_ply_separator(data_[pos_])) ++pos_;
    record_start_ = pos_;
  }
  bool end_record() const {
    if (!ascii_) return true;
    size_t end = pos_;
    while (end < data_.size() && data_[end] != '\n' && is_ply_separator(data_[end])) ++end;
    if (end < data_.size() && data_[end] != '\n') return false;
    return data_.substr(record_start_, pos_ - record_start_).find('\n') == std::string_view::npos;
  }

 private:
  std::string_view data_;
  bool ascii_;
  bool big_endian_;
  size_t pos_ = 0;
  size_t record_start_ = 0;
};

void scan_ply(const std::string& path, std::string_view bytes, const MeshFileLimits& limits,
              MeshFileScan& scan) {
  LineReader lines(bytes);
  std::string_view line;
  std::vector<std::string_view> tok;
  lines.next(line);  // "ply"
  std::string encoding;
  std::vector<PlyElement> elements;
  size_t data_offset = std::string_view::npos;
  size_t consumed = line.size() + 1;
  while (lines.next(line)) {
    consumed += line.size() + 1;
    tokenize(line, tok);
    if (tok.empty()) continue;
    const std::string_view key = tok[0];
    if (key == "end_header") {
      data_offset = std::min(consumed, bytes.size());
      break;
    }
    if (key == "comment" || key == "obj_info") {
      detect_unit(line, scan);
    } else if (key == "format") {
      if (tok.size() < 2) fail(MeshErrorCode::kMalformed, path, "its PLY format line is incomplete");
      encoding = std::string(tok[1]);
      if (encoding != "ascii" && encoding != "binary_little_endian" && encoding != "binary_big_endian") {
        fail(MeshErrorCode::kMalformed, path, "its PLY format " + quoted(tok[1]) + " is unknown");
      }
    } else if (key == "element") {
      PlyElement e;
      if (tok.size() < 3 || !parse_int(tok[2], e.count) || e.count < 0) {
        fail(MeshErrorCode::kMalformed, path,
             "header line " + std::to_string(lines.number()) + " " + quoted(line) +
                 " is not 'element NAME COUNT'");
      }
      e.name = std::string(tok[1]);
      elements.push_back(e);
    } else if (key == "property") {
      PlyProperty p;
      bool ok = !elements.empty() && tok.size() >= 3;
      if (ok && tok[1] == "list") {
        ok = tok.size() >= 5;
        if (ok) {
          p.count_type = ply_type(tok[2]);
          p.type = ply_type(tok[3]);
          p.name = std::string(tok[4]);
          ok = p.count_type != kBadType && p.type != kBadType && p.count_type != kFloat32 &&
               p.count_type != kFloat64;
        }
      } else if (ok) {
        p.type = ply_type(tok[1]);
        p.name = std::string(tok[2]);
        ok = p.type != kBadType;
      }
      if (!ok) {
        fail(MeshErrorCode::kMalformed, path,
             "header line " + std::to_string(lines.number()) + " " + quoted(line) +
                 " is not a valid PLY property");
      }
      elements.back().props.push_back(p);
    } else {
      fail(MeshErrorCode::kMalformed, path,
           "header line " + std::to_string(lines.number()) + " " + quoted(line) +
               " is not a PLY header keyword");
    }
  }
  if (data_offset == std::string_view::npos) {
    fail(MeshErrorCode::kMalformed, path, "its PLY header has no end_header line");
  }
  if (encoding.empty()) fail(MeshErrorCode::kMalformed, path, "its PLY header has no format line");
  const bool ascii = encoding == "ascii";

  // Locate the vertex and face elements and the properties gbc needs.
  const PlyElement* vertex = nullptr;
  const PlyElement* face = nullptr;
  for (const PlyElement& e : elements) {
    if (e.name == "vertex" && !vertex) vertex = &e;
    if (e.name == "face" && !face) face = &e;
  }
  auto has = [](const PlyElement* e, const char* name, bool list) {
    if (!e) return false;
    for (const PlyProperty& p : e->props) {
      if (p.name == name && (p.count_type != kBadType) == list) return true;
    }
    return false;
  };
  if (!has(vertex, "x", false) || !has(vertex, "y", false) || !has(vertex, "z", false)) {
    fail(MeshErrorCode::kMalformed, path, "its PLY header has no vertex element with x, y and z");
  }
  const bool face_list = has(face, "vertex_indices", true) || has(face, "vertex_index", true);
  if (!face_list || face->count == 0) {
    fail(MeshErrorCode::kNoTriangles, path,
         "it is a point cloud: its PLY header declares " + std::to_string(vertex->count) +
             " vertices and no face with a vertex_indices list");
  }

  // Minimum bytes the declared counts need (lists may be empty; ascii numbers take >= 2 bytes).
  const long long available = static_cast<long long>(bytes.size() - data_offset);
  long long needed = 0;
  bool fits = true;
  for (const PlyElement& e : elements) {
    long long per = 0;
    for (const PlyProperty& p : e.props) {
      per += ascii ? 2 : ply_size(p.count_type != kBadType ? p.count_type : p.type);
    }
    if (per == 0) continue;
    if (e.count > available) fits = false;
    if (fits) needed += e.count * per;
    if (needed > available + 1) fits = false;
  }
  if (!fits) {
    std::ostringstream msg;
    msg << "its header declares " << vertex->count << " vertices and " << face->count
        << " faces, more than the " << available << " bytes after the header can hold";
    fail(MeshErrorCode::kHeaderCountsExceedFile, path, msg.str());
  }
  check_limits(path, "vertices", vertex->count, limits.max_vertices, "max_vertices");
  check_limits(path, "faces", face->count, limits.max_faces, "max_faces");

  // Full pass: every value parses, coordinates are finite, face indices exist.
  PlyValues values(bytes.substr(data_offset), ascii, encoding == "binary_big_endian");
  const long long nv = vertex->count;
  double value = 0.0;
  bool ok = true;
  std::string_view token;
  auto truncated = [&](const PlyElement& e, long long i) {
    fail(MeshErrorCode::kHeaderCountsExceedFile, path,
         "its header declares " + std::to_string(e.count) + " " + e.name +
             " elements but the data ends inside element " + std::to_string(i));
  };
  for (const PlyElement& e : elements) {
    const bool is_vertex = &e == vertex;
    const bool is_face = &e == face;
    for (long long i = 0; i < e.count; ++i) {
      values.begin_record();
      for (const PlyProperty& p : e.props) {
        if (p.count_type == kBadType) {
          if (!values.next(p.type, value, ok, token)) truncated(e, i);
          if (!ok) {
            fail(MeshErrorCode::kMalformed, path,
                 e.name + " " + std::to_string(i) + " has the " + p.name + " value " + quoted(token) +
                     ", which is not a number");
          }
          if (is_vertex && (p.name == "x" || p.name == "y" || p.name == "z") && !std::isfinite(value)) {
            std::ostringstream msg;
            msg << "vertex " << i << " has the non-finite coordinate " << p.name << " = " << value;
            fail(MeshErrorCode::kNonFiniteCoordinates, path, msg.str());
          }
          continue;
        }
        if (!values.next(p.count_type, value, ok, token)) truncated(e, i);
        // Range before the cast: a double beyond long long does not convert (undefined
        // behaviour; an ascii list length of 3e39 found by fuzz_mesh_ply).
        const bool in_range = ok && value >= 0.0 && value < 9.2e18;
        const long long n = in_range ? static_cast<long long>(value) : -1;
        if (!in_range || static_cast<double>(n) != value) {
          fail(MeshErrorCode::kMalformed, path,
               e.name + " " + std::to_string(i) + " has the list length " +
                   (ascii ? quoted(token) : std::to_string(value)) + ", which is not a count");
        }
        const bool indices = is_face && (p.name == "vertex_indices" || p.name == "vertex_index");
        if (indices && n < 3) {
          fail(MeshErrorCode::kMalformed, path,
               "face " + std::to_string(i) + " has " + std::to_string(n) +
                   " vertex indices, fewer than the 3 a face needs");
        }
        if (!indices && !ascii) {
          if (!values.skip_binary(p.type, n)) truncated(e, i);
          continue;
        }
        for (long long j = 0; j < n; ++j) {
          if (!values.next(p.type, value, ok, token)) truncated(e, i);
          if (!ok) {
            fail(MeshErrorCode::kMalformed, path,
                 e.name + " " + std::to_string(i) + " has the list value " + quoted(token) +
                     ", which is not a number");
          }
          if (indices && (value < 0 || value >= static_cast<double>(nv) || value != std::floor(value))) {
            std::ostringstream msg;
            msg << "face " << i << " refers to vertex " << value << ", outside [0, " << nv << ")";
            fail(MeshErrorCode::kIndexOutOfRange, path, msg.str());
          }
        }
      }
      if (!values.end_record()) {
        fail(MeshErrorCode::kMalformed, path,
             e.name + " " + std::to_string(i) + " does not fill exactly one line (ascii PLY holds one " + e.name +
                 " per line, with " + std::to_string(e.props.size()) + " properties)");
      }
    }
  }
  scan.format = ascii ? MeshFormat::kPlyAscii : MeshFormat::kPlyBinary;
  scan.vertices = nv;
  scan.faces = face->count;
}

// ---------------------------------------------------------------- STL
std::uint32_t read_u32_le(const char* p) {
  unsigned char b[4];
  std::memcpy(b, p, 4);
  return static_cast<std::uint32_t>(b[0]) | (static_cast<std::uint32_t>(b[1]) << 8) |
         (static_cast<std::uint32_t>(b[2]) << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
}

float read_f32_le(const char* p) {
  const std::uint32_t u = read_u32_le(p);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

void scan_stl_binary(const std::string& path, std::string_view bytes, const MeshFileLimits& limits,
                     MeshFileScan& scan) {
  if (bytes.size() < 84) {
    fail(MeshErrorCode::kMalformed, path,
         "it has " + std::to_string(bytes.size()) +
             " bytes, fewer than the 84-byte header of a binary STL file");
  }
  const long long n = read_u32_le(bytes.data() + 80);
  const long long needed = 84 + 50 * n;
  if (needed > static_cast<long long>(bytes.size())) {
    fail(MeshErrorCode::kHeaderCountsExceedFile, path,
         "its binary STL header declares " + std::to_string(n) + " triangles, which need " +
             std::to_string(needed) + " bytes, but the file has " + std::to_string(bytes.size()));
  }
  check_limits(path, "faces", n, limits.max_faces, "max_faces");
  check_limits(path, "vertices", 3 * n, limits.max_vertices, "max_vertices");
  if (n == 0) fail(MeshErrorCode::kNoTriangles, path, "its binary STL header declares 0 triangles");
  for (long long i = 0; i < n; ++i) {
    const char* rec = bytes.data() + 84 + 50 * i;
    for (int k = 0; k < 9; ++k) {
      const float x = read_f32_le(rec + 12 + 4 * k);
      if (!std::isfinite(x)) {
        std::ostringstream msg;
        msg << "triangle " << i << " has the non-finite coordinate " << x;
        fail(MeshErrorCode::kNonFiniteCoordinates, path, msg.str());
      }
    }
  }
  scan.format = MeshFormat::kStlBinary;
  scan.vertices = 3 * n;
  scan.faces = n;
}

void scan_stl_ascii(const std::string& path, std::string_view bytes, const MeshFileLimits& limits,
                    MeshFileScan& scan) {
  LineReader lines(bytes);
  std::string_view line;
  std::vector<std::string_view> tok;
  long long nv = 0, nf = 0, in_facet = 0, facet_line = 0;
  // assimp needs exactly 3 vertices per facet and a parsable normal; say so precisely here.
  auto close_facet = [&]() {
    if (nf > 0 && in_facet != 3) {
      fail(MeshErrorCode::kMalformed, path,
           "facet " + std::to_string(nf - 1) + " on line " + std::to_string(facet_line) + " has " +
               std::to_string(in_facet) + " vertices instead of 3");
    }
  };
  while (lines.next(line)) {
    tokenize(line, tok);
    if (tok.empty()) continue;
    const std::string key = lower(tok[0]);
    if (key == "facet") {
      close_facet();
      double n = 0.0;
      if (tok.size() != 5 || lower(tok[1]) != "normal" || !parse_double(tok[2], n) ||
          !parse_double(tok[3], n) || !parse_double(tok[4], n)) {
        fail(MeshErrorCode::kMalformed, path,
             "line " + std::to_string(lines.number()) + " " + quoted(line) +
                 " is not 'facet normal X Y Z'");
      }
      ++nf;
      in_facet = 0;
      facet_line = lines.number();
      check_limits(path, "faces", nf, limits.max_faces, "max_faces");
    } else if (key == "vertex") {
      if (nf == 0) {
        fail(MeshErrorCode::kMalformed, path,
             "the vertex on line " + std::to_string(lines.number()) + " comes before any facet");
      }
      ++in_facet;
      if (tok.size() < 4) {
        fail(MeshErrorCode::kMalformed, path,
             "line " + std::to_string(lines.number()) + " has a vertex with " +
                 std::to_string(tok.size() - 1) + " coordinates instead of 3");
      }
      for (int k = 1; k <= 3; ++k) {
        double x = 0.0;
        if (!parse_double(tok[k], x)) {
          fail(MeshErrorCode::kMalformed, path,
               "line " + std::to_string(lines.number()) + " has the vertex coordinate " +
                   quoted(tok[k]) + ", which is not a number");
        }
        if (!std::isfinite(x)) {
          fail(MeshErrorCode::kNonFiniteCoordinates, path,
               "the vertex on line " + std::to_string(lines.number()) +
                   " has the non-finite coordinate " + quoted(tok[k]));
        }
      }
      ++nv;
      check_limits(path, "vertices", nv, limits.max_vertices, "max_vertices");
    }
  }
  if (nf == 0) fail(MeshErrorCode::kNoTriangles, path, "its ASCII STL holds no facet");
  close_facet();
  scan.format = MeshFormat::kStlAscii;
  scan.vertices = nv;
  scan.faces = nf;
}

// ---------------------------------------------------------------- glTF / GLB
// assimp 5.2's glTF 2 importer dereferences a null face when the first index of a LINE_LOOP
// primitive is out of range (found by tests/fuzz, regressions/mesh_glb/): refuse line loops
// before assimp sees them. gbc ignores lines anyway. JSON that does not parse is left to assimp.
void check_gltf_primitives(const std::string& path, std::string_view json_text) {
  const nlohmann::json doc = nlohmann::json::parse(json_text.begin(), json_text.end(), nullptr, false);
  if (!doc.is_object() || !doc.contains("meshes") || !doc["meshes"].is_array()) return;
  const nlohmann::json& meshes = doc["meshes"];
  for (size_t m = 0; m < meshes.size(); ++m) {
    if (!meshes[m].is_object() || !meshes[m].contains("primitives") || !meshes[m]["primitives"].is_array()) continue;
    const nlohmann::json& primitives = meshes[m]["primitives"];
    for (size_t p = 0; p < primitives.size(); ++p) {
      if (primitives[p].is_object() && primitives[p].contains("mode") && primitives[p]["mode"] == 2) {
        fail(MeshErrorCode::kMalformed, path,
             "its glTF mesh " + std::to_string(m) + " has a LINE_LOOP primitive (" + std::to_string(p) +
                 ", mode 2), which gbc does not read (it reads triangles)");
      }
    }
  }
}

void scan_glb(const std::string& path, std::string_view bytes, MeshFileScan& scan) {
  if (bytes.size() < 20) {
    fail(MeshErrorCode::kMalformed, path,
         "it has " + std::to_string(bytes.size()) + " bytes, too few for a GLB header and chunk");
  }
  const std::uint32_t version = read_u32_le(bytes.data() + 4);
  const std::uint32_t length = read_u32_le(bytes.data() + 8);
  const std::uint32_t chunk = read_u32_le(bytes.data() + 12);
  if (version != 1 && version != 2) {
    fail(MeshErrorCode::kMalformed, path, "its GLB version is " + std::to_string(version) + ", not 1 or 2");
  }
  if (length > bytes.size() || 20ull + chunk > bytes.size()) {
    fail(MeshErrorCode::kHeaderCountsExceedFile, path,
         "its GLB header declares " + std::to_string(length) + " bytes and a first chunk of " +
             std::to_string(chunk) + " bytes, but the file has " + std::to_string(bytes.size()));
  }
  if (read_u32_le(bytes.data() + 16) == 0x4E4F534Au) check_gltf_primitives(path, bytes.substr(20, chunk));  // "JSON"
  scan.format = MeshFormat::kGlb;
  scan.declared_unit = LengthUnit::kMetre;
  scan.unit_statement = "glTF is in metres by specification";
}

// ---------------------------------------------------------------- detection
bool starts_with_ci(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && lower(s.substr(0, prefix.size())) == prefix;
}

bool is_off_keyword(std::string_view token) {
  const std::string t = lower(token);
  return t.size() >= 3 && t.size() <= 6 && t.compare(t.size() - 3, 3, "off") == 0;
}

bool looks_like_obj(std::string_view bytes) {
  LineReader lines(bytes.substr(0, std::min<size_t>(bytes.size(), 1 << 16)));
  std::string_view line;
  std::vector<std::string_view> tok;
  while (lines.next(line)) {
    tokenize(line, tok);
    if (tok.empty() || tok[0][0] == '#') continue;
    static const char* keys[] = {"v", "vt", "vn", "vp", "f", "o", "g", "s", "mtllib", "usemtl", "l", "p"};
    for (const char* k : keys) {
      if (tok[0] == k) return true;
    }
    return false;
  }
  return false;
}

}  // namespace

const char* to_string(MeshFormat format) {
  switch (format) {
    case MeshFormat::kObj: return "obj";
    case MeshFormat::kPlyAscii: return "ply-ascii";
    case MeshFormat::kPlyBinary: return "ply-binary";
    case MeshFormat::kStlAscii: return "stl-ascii";
    case MeshFormat::kStlBinary: return "stl-binary";
    case MeshFormat::kOff: return "off";
    case MeshFormat::kGltf: return "gltf";
    case MeshFormat::kGlb: return "glb";
  }
  return "?";
}

MeshFileScan scan_mesh_file(const std::string& path, std::string_view bytes,
                            const MeshFileLimits& limits) {
  MeshFileScan scan;
  const std::string ext = extension_of(path);
  size_t first = 0;
  while (first < bytes.size() && is_space(bytes[first])) ++first;
  if (first == bytes.size()) {
    fail(MeshErrorCode::kEmptyFile, path,
         bytes.empty() ? "the file is empty" : "the file holds only whitespace");
  }
  const std::string_view head = bytes.substr(first, 256);
  std::vector<std::string_view> tok;
  tokenize(head.substr(0, head.find('\n')), tok);

  if (bytes.size() >= 4 && (bytes.substr(0, 4) == "ply\n" || bytes.substr(0, 5) == "ply\r\n")) {
    scan_ply(path, bytes, limits, scan);
    return scan;
  }
  if (bytes.size() >= 4 && bytes.substr(0, 4) == "glTF") {
    scan_glb(path, bytes, scan);
    return scan;
  }
  if (!tok.empty() && is_off_keyword(tok[0])) {
    scan.format = MeshFormat::kOff;
    scan_off(path, bytes, limits, scan);
    return scan;
  }
  // Binary STL: exact size match wins even when the 80-byte header starts with "solid".
  const bool stl_size_matches =
      bytes.size() >= 84 && 84ull + 50ull * read_u32_le(bytes.data() + 80) == bytes.size();
  if (starts_with_ci(bytes.substr(first), "solid")) {
    const std::string_view probe = bytes.substr(0, 4096);
    const bool text = std::all_of(probe.begin(), probe.end(), [](char c) {
      const unsigned char u = static_cast<unsigned char>(c);
      return u >= 0x20 ? u < 0x7f : is_space(c);
    });
    if (text && !stl_size_matches) {
      scan_stl_ascii(path, bytes, limits, scan);
      return scan;
    }
  }
  if (stl_size_matches || ext == "stl") {
    scan_stl_binary(path, bytes, limits, scan);
    return scan;
  }
  if (bytes[first] == '{' && (ext == "gltf" || bytes.find("\"asset\"") != std::string_view::npos)) {
    check_gltf_primitives(path, bytes);
    scan.format = MeshFormat::kGltf;
    scan.declared_unit = LengthUnit::kMetre;
    scan.unit_statement = "glTF is in metres by specification";
    return scan;
  }
  if (ext == "obj" || looks_like_obj(bytes)) {
    scan.format = MeshFormat::kObj;
    scan_obj(path, bytes, limits, scan);
    return scan;
  }
  if (ext == "ply" || ext == "off" || ext == "gltf" || ext == "glb") {
    fail(MeshErrorCode::kMalformed, path,
         "its name says ." + ext + " but its content does not start like a " + ext + " file (it begins " +
             quoted(tok.empty() ? std::string_view() : tok[0]) + ")");
  }
  fail(MeshErrorCode::kUnknownFormat, path,
       "its content is not OBJ, PLY, STL, OFF, glTF or GLB" +
           (ext.empty() ? std::string() : " (the extension is ." + ext + ")") +
           ", the only formats gbc accepts");
}

}  // namespace gbc
