// core/image: withChannel gathers one channel of another image under a new name, every value
// and the original channels kept.
#include "core/image.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace penumbra {
namespace {

TEST(Image, WithChannelAppendsTheSourcesFirstChannel) {
  Image colour(3, 2, {"R", "G", "B", "A"}), att(3, 2, {"Y", "A"});
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      for (int c = 0; c < 4; ++c) colour.at(x, y, c) = static_cast<float>(100 * c + 10 * y + x);
      att.at(x, y, 0) = 0.5f + 0.1f * static_cast<float>(x + 3 * y);
      att.at(x, y, 1) = 7.0f;  // not taken
    }
  const Image out = withChannel(colour, att, "Y");
  ASSERT_EQ(out.channels(), (std::vector<std::string>{"R", "G", "B", "A", "Y"}));
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      for (int c = 0; c < 4; ++c) EXPECT_EQ(out.at(x, y, c), colour.at(x, y, c));
      EXPECT_EQ(out.at(x, y, 4), att.at(x, y, 0));
    }
  EXPECT_THROW(withChannel(colour, Image(2, 2, {"Y"}), "Y"), InternalError);
}

}  // namespace
}  // namespace penumbra
