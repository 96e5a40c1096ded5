// Serialize / deserialize time of the 200k-vertex MeshRequest through the fastddsgen-generated
// serializer, against the same mesh as sequences of structs (bench-only type), in one run.
//
//   bench_idl_serialize [runs]      (default 15; prints medians)
#include "idl_samples.h"

#include "gbc/MeshRequestPubSubTypes.h"
#include "gbc/SegmentedMeshPubSubTypes.h"
#include "gbc_bench/BenchMesh.h"
#include "gbc_bench/BenchMeshPubSubTypes.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

using eprosima::fastrtps::rtps::SerializedPayload_t;

namespace {

double median_ms(int runs, const std::function<void()>& f) {
  std::vector<double> t;
  f();  // warm-up: page in buffers
  for (int i = 0; i < runs; ++i) {
    const auto a = std::chrono::steady_clock::now();
    f();
    const auto b = std::chrono::steady_clock::now();
    t.push_back(std::chrono::duration<double, std::milli>(b - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

struct Row {
  std::string name;
  uint32_t bytes = 0;
  double size_ms = 0, ser_ms = 0, de_fresh_ms = 0, de_reuse_ms = 0;
};

template <class PubSubType, class T>
Row measure(const std::string& name, T& sample, int runs) {
  PubSubType type;
  Row r;
  r.name = name;
  uint32_t size = 0;
  r.size_ms = median_ms(runs, [&] { size = type.getSerializedSizeProvider(&sample)(); });
  SerializedPayload_t payload(size);
  r.ser_ms = median_ms(runs, [&] {
    if (!type.serialize(&sample, &payload)) std::abort();
  });
  r.bytes = payload.length;
  r.de_fresh_ms = median_ms(runs, [&] {
    T out;
    if (!type.deserialize(&payload, &out)) std::abort();
  });
  T reused;
  r.de_reuse_ms = median_ms(runs, [&] {
    if (!type.deserialize(&payload, &reused)) std::abort();
  });
  if (!(reused == sample)) std::abort();
  return r;
}

gbc_bench::StructMesh to_struct_mesh(const gbc::msg::MeshRequest& m) {
  gbc_bench::StructMesh s;
  s.request_id(m.request_id().to_string());
  std::vector<gbc_bench::Vertex> v(m.vertices().size() / 3);
  for (size_t i = 0; i < v.size(); ++i) {
    v[i].x(m.vertices()[3 * i]); v[i].y(m.vertices()[3 * i + 1]); v[i].z(m.vertices()[3 * i + 2]);
  }
  std::vector<gbc_bench::Triangle> t(m.triangles().size() / 3);
  for (size_t i = 0; i < t.size(); ++i) {
    t[i].v0(m.triangles()[3 * i]); t[i].v1(m.triangles()[3 * i + 1]); t[i].v2(m.triangles()[3 * i + 2]);
  }
  s.vertices(std::move(v));
  s.triangles(std::move(t));
  return s;
}

double mb_per_s(uint32_t bytes, double ms) { return ms > 0 ? bytes / 1e6 / (ms / 1e3) : 0.0; }

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 15;
  gbc::msg::MeshRequest flat = gbc_test::make_mesh_request();  // 200k vertices, 400k triangles
  gbc_bench::StructMesh structs = to_struct_mesh(flat);
  gbc::msg::SegmentedMesh seg = gbc_test::make_segmented_mesh(500, 400);

  std::vector<Row> rows;
  rows.push_back(measure<gbc::msg::MeshRequestPubSubType>("MeshRequest (flat sequences)", flat, runs));
  rows.push_back(measure<gbc_bench::StructMeshPubSubType>("same mesh, sequence<struct>", structs, runs));
  rows.push_back(measure<gbc::msg::SegmentedMeshPubSubType>("SegmentedMesh (flat + labels)", seg, runs));

  std::printf("200,000 vertices, 400,000 triangles; median of %d runs\n\n", runs);
  std::printf("%-30s %10s %8s %9s %8s %9s %8s %9s %8s\n", "type", "bytes", "size ms", "ser ms", "ser MB/s",
              "de ms", "de MB/s", "de-re ms", "de-re MB/s");
  for (const Row& r : rows) {
    std::printf("%-30s %10u %8.4f %9.3f %8.0f %9.3f %8.0f %9.3f %8.0f\n", r.name.c_str(), r.bytes, r.size_ms,
                r.ser_ms, mb_per_s(r.bytes, r.ser_ms), r.de_fresh_ms, mb_per_s(r.bytes, r.de_fresh_ms),
                r.de_reuse_ms, mb_per_s(r.bytes, r.de_reuse_ms));
  }
  std::printf("\nsequence<struct> / flat: serialize x%.1f, deserialize (fresh) x%.1f, deserialize (reused) x%.1f\n",
              rows[1].ser_ms / rows[0].ser_ms, rows[1].de_fresh_ms / rows[0].de_fresh_ms,
              rows[1].de_reuse_ms / rows[0].de_reuse_ms);
  std::printf("size ms: getSerializedSizeProvider; de: into a fresh sample; de-re: into a reused sample\n");

  // fastddsgen 2.3 with -typeobject calls register<File>Types() (TypeObjectFactory lookups under
  // a mutex) in the default constructor of every generated struct: deserializing N structs into
  // a fresh sequence pays it N times. This is what makes the "de" column of sequence<struct> so
  // slow, on top of the element-by-element CDR that the "de-re" column shows.
  const size_t n = 100000;
  const double ctor_ms = median_ms(std::min(runs, 5), [&] { std::vector<gbc_bench::Vertex> v(n); });
  std::printf("default-constructing one generated struct (typeobject registration): %.2f us\n",
              ctor_ms * 1e3 / static_cast<double>(n));
  return 0;
}
