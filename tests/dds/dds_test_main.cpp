// main() of every test executable that starts DDS participants: before any participant exists,
// point Fast DDS at the loopback-only test profiles and stop it from reading a
// DEFAULT_FASTRTPS_PROFILES.xml from the working directory.
#include <gtest/gtest.h>

#include <cstdlib>

int main(int argc, char** argv) {
  setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  setenv("FASTRTPS_DEFAULT_PROFILES_FILE", GBC_TEST_DDS_PROFILES, 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
