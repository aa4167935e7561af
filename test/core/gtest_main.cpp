#include <gtest/gtest.h>

// Debian's catkin links gtest without gtest_main.
int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
