# Message types: round trips through the generated serializers, and their speed.
gbc_add_test(mesh_request_roundtrip_test
  SOURCES mesh_request_roundtrip_test.cpp
  LIBS gbc_idl)

# Not a ctest test: prints serialize / deserialize times of the 200k-vertex MeshRequest,
# flat sequences against a sequence of structs. Run: build/tests/idl/bench_idl_serialize
gbc_add_bench(bench_idl_serialize
  SOURCES serialize_bench.cpp
  LIBS gbc_idl gbc_idl_bench)

# The large MeshRequest through a real DataWriter / DataReader (loopback UDP, one process).
gbc_add_test(mesh_request_dds_test
  SOURCES mesh_request_dds_test.cpp
  LIBS gbc_idl
  DDS_DOMAIN 10)
