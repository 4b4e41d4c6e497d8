// core/text_file: a file's bytes read back as written, and nothing for what is not a file.
#include "core/text_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.h"

namespace penumbra {
namespace {

TEST(TextFile, ReadsBackTheBytesWritten) {
  const std::string dir = ::testing::TempDir() + "/text_file_test";
  std::filesystem::create_directories(dir);
  const std::string text = std::string("line 1\r\nline 2\n\0binary\xff", 24);
  writeTextAtomically(dir + "/a.txt", text);
  std::optional<std::string> back = readTextFile(dir + "/a.txt");
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, text);
  writeTextAtomically(dir + "/empty.txt", "");
  EXPECT_EQ(readTextFile(dir + "/empty.txt"), std::string());
  EXPECT_FALSE(readTextFile(dir + "/missing.txt"));
  EXPECT_FALSE(readTextFile(dir));  // a folder
}

}  // namespace
}  // namespace penumbra
