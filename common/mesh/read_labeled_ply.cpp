#include "mesh/read_labeled_ply.h"

#include "mesh/mesh_intake_error.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace gbc {
namespace {

struct Property {
  std::string name;
  int bytes = 0;
  char kind = 'f';  // 'i' signed, 'u' unsigned, 'f' floating
};

bool parse_type(const std::string& t, Property& p) {
  static const struct { const char* name; int bytes; char kind; } kTypes[] = {
      {"char", 1, 'i'},  {"int8", 1, 'i'},   {"uchar", 1, 'u'},   {"uint8", 1, 'u'},
      {"short", 2, 'i'}, {"int16", 2, 'i'},  {"ushort", 2, 'u'},  {"uint16", 2, 'u'},
      {"int", 4, 'i'},   {"int32", 4, 'i'},  {"uint", 4, 'u'},    {"uint32", 4, 'u'},
      {"float", 4, 'f'}, {"float32", 4, 'f'}, {"double", 8, 'f'}, {"float64", 8, 'f'}};
  for (const auto& k : kTypes) {
    if (t == k.name) {
      p.bytes = k.bytes;
      p.kind = k.kind;
      return true;
    }
  }
  return false;
}

double decode(const unsigned char* b, const Property& p) {
  switch (p.kind) {
    case 'i':
      if (p.bytes == 1) { std::int8_t v; std::memcpy(&v, b, 1); return v; }
      if (p.bytes == 2) { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      { std::int32_t v; std::memcpy(&v, b, 4); return v; }
    case 'u':
      if (p.bytes == 1) return b[0];
      if (p.bytes == 2) { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
    default:
      if (p.bytes == 4) { float v; std::memcpy(&v, b, 4); return v; }
      { double v; std::memcpy(&v, b, 8); return v; }
  }
}

}  // namespace

LabeledPoints read_labeled_ply(const std::string& path, long long max_vertices) {
  MeshErrorCode code = MeshErrorCode::kMalformed;
  auto fail = [&](const std::string& why) {
    throw MeshIntakeError(code, path, "read_labeled_ply: " + path + ": " + why);
  };
  {
    std::ifstream probe(path);
    if (!probe) {
      code = MeshErrorCode::kFileNotFound;
      fail("cannot open the file");
    }
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    code = MeshErrorCode::kUnreadable;
    fail("cannot open the file");
  }
  in.seekg(0, std::ios::end);
  const long long file_size = static_cast<long long>(in.tellg());
  in.seekg(0);
  std::string line;
  if (file_size == 0) {
    code = MeshErrorCode::kEmptyFile;
    fail("the file is empty");
  }
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) {
    code = MeshErrorCode::kUnknownFormat;
    fail("not a PLY file (no 'ply' magic)");
  }
  bool ascii = false, have_format = false, in_vertex = false, vertex_seen = false, after_vertex = false;
  long long count = -1;
  std::vector<Property> props;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "end_header") break;
    if (key == "format") {
      std::string f;
      words >> f;
      if (f == "ascii") ascii = true;
      else if (f != "binary_little_endian") fail("unsupported format '" + f + "' (ascii or binary_little_endian only)");
      have_format = true;
    } else if (key == "element") {
      std::string name;
      long long n = -1;
      words >> name >> n;
      if (in_vertex) after_vertex = true;
      in_vertex = name == "vertex";
      if (in_vertex) {
        if (vertex_seen) fail("two vertex elements");
        if (!props.empty() || after_vertex) fail("the vertex element must come first");
        vertex_seen = true;
        count = n;
      } else if (!vertex_seen) {
        fail("the vertex element must come first (found '" + name + "' before it)");
      }
    } else if (key == "property" && in_vertex) {
      std::string type;
      words >> type;
      if (type == "list") fail("list-typed vertex property");
      Property p;
      words >> p.name;
      if (!parse_type(type, p)) fail("unknown property type '" + type + "'");
      props.push_back(p);
    }
  }
  if (!in) fail("the header has no end_header");
  if (!have_format) fail("the header has no format line");
  if (!vertex_seen || count < 0) fail("no vertex element");
  const long long data_bytes = file_size - static_cast<long long>(in.tellg());
  int ix = -1, iy = -1, iz = -1, il = -1;
  int record = 0;
  for (size_t i = 0; i < props.size(); ++i) {
    const std::string& n = props[i].name;
    if (n == "x") ix = static_cast<int>(i);
    if (n == "y") iy = static_cast<int>(i);
    if (n == "z") iz = static_cast<int>(i);
    if (n == "label") il = static_cast<int>(i);
    record += props[i].bytes;
  }
  LabeledPoints out;
  if (il < 0) {
    for (size_t i = 0; i < props.size(); ++i) if (props[i].name == "segmentation") il = static_cast<int>(i);
  }
  if (ix < 0 || iy < 0 || iz < 0) fail("the vertex element lacks x, y or z");
  code = MeshErrorCode::kTooLarge;
  if (count > max_vertices) fail(std::to_string(count) + " vertices exceed the limit of " + std::to_string(max_vertices));
  code = MeshErrorCode::kHeaderCountsExceedFile;
  if (ascii ? count > data_bytes / 6 + 1 : count * record > data_bytes) {
    fail("the header announces " + std::to_string(count) + " vertices but the file holds only " +
         std::to_string(data_bytes) + " bytes of data");
  }
  code = MeshErrorCode::kMalformed;
  out.has_labels = il >= 0;
  out.label_property = il >= 0 ? props[static_cast<size_t>(il)].name : "";
  out.points.resize(count, 3);
  out.labels = Eigen::VectorXi::Zero(count);
  std::vector<double> values(props.size());
  std::vector<unsigned char> buffer(static_cast<size_t>(record));
  for (long long v = 0; v < count; ++v) {
    if (ascii) {
      for (size_t i = 0; i < props.size(); ++i) {
        if (!(in >> values[i])) fail("vertex " + std::to_string(v) + ": truncated or bad number");
      }
    } else {
      if (!in.read(reinterpret_cast<char*>(buffer.data()), record)) fail("truncated at vertex " + std::to_string(v));
      int offset = 0;
      for (size_t i = 0; i < props.size(); ++i) {
        values[i] = decode(buffer.data() + offset, props[i]);
        offset += props[i].bytes;
      }
    }
    out.points.row(v) << values[static_cast<size_t>(ix)], values[static_cast<size_t>(iy)], values[static_cast<size_t>(iz)];
    if (!out.points.row(v).allFinite()) code = MeshErrorCode::kNonFiniteCoordinates;
    if (!out.points.row(v).allFinite()) fail("vertex " + std::to_string(v) + " has a non-finite coordinate");
    if (il >= 0) out.labels(v) = static_cast<int>(std::lround(values[static_cast<size_t>(il)]));
  }
  return out;
}

}  // namespace gbc
