#include <gtest/gtest.h>

#include "laser_moving_obstacles/core/error_message.h"

namespace laser_moving_obstacles {
namespace {

TEST(ConciseErrorMessage, AnMrptExceptionIsItsMessagesWithoutBannerLocationOrStack) {
  const std::string what =
      "==== MRPT exception ====\n"
      "Message:  Trying to read from a non-scalar. Actual node type: `sequence`\n"
      "Location: /usr/include/mrpt/containers/yaml.h:1254: [T mrpt::containers::implAsGetter()]\n"
      "Call stack backtrace:\n"
      "[0 ] (unknown file) double mrpt::containers::internal::implAsGetter<double>()\n"
      "[1 ]     0x7f3b35c42132 \n";
  EXPECT_EQ(conciseErrorMessage(what), "Trying to read from a non-scalar. Actual node type: `sequence`");
}

TEST(ConciseErrorMessage, OtherTextIsJoinedOnOneLine) {
  EXPECT_EQ(conciseErrorMessage("Error reading version line"), "Error reading version line");
  EXPECT_EQ(conciseErrorMessage("first\nsecond\n"), "first; second");
  EXPECT_EQ(conciseErrorMessage("class 'a\rb\x0b' is not registered"), "class 'a?b?' is not registered");
}

}  // namespace
}  // namespace laser_moving_obstacles
