// Named files are read only when regular and within their size limit: a device, a pipe or a
// directory is refused at once (a pipe would block, /dev/zero would never end).
#include "core/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "core/error.h"

namespace mcsp {
namespace {

class InputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char name[] = "/tmp/mcsp_input_file_XXXXXX";
    ASSERT_NE(::mkdtemp(name), nullptr);
    dir_ = name;
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }

  std::string Write(const std::string& name, const std::string& bytes) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  std::string dir_;
};

std::string ErrorOf(const std::string& path, std::int64_t max_bytes) {
  try {
    ReadInputFile(path, max_bytes, "scenario");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(InputFileTest, ReadsARegularFileUpToItsLimit) {
  const std::string path = Write("ten.txt", "0123456789");
  EXPECT_EQ(ReadInputFile(path, 10, "scenario"), "0123456789");
  EXPECT_EQ(ErrorOf(path, 9), path + ": scenario file of 10 bytes, more than the 9 bytes accepted");
  EXPECT_EQ(ReadInputFile(Write("empty.txt", ""), 10, "scenario"), "");
}

TEST_F(InputFileTest, RefusesWhatIsNotARegularFile) {
  EXPECT_EQ(ErrorOf(dir_, 1000), dir_ + ": is a directory, not a scenario file");
  EXPECT_EQ(ErrorOf("/dev/zero", 1000), "/dev/zero: is a device, not a scenario file");
  const std::string fifo = dir_ + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(ErrorOf(fifo, 1000), fifo + ": is a pipe, not a scenario file");  // without blocking
  EXPECT_EQ(ErrorOf(dir_ + "/missing", 1000),
            dir_ + "/missing: cannot open scenario file: No such file or directory");
  // Through a symbolic link, what it points to counts.
  const std::string link = dir_ + "/link";
  ASSERT_EQ(::symlink("/dev/zero", link.c_str()), 0);
  EXPECT_EQ(ErrorOf(link, 1000), link + ": is a device, not a scenario file");
}

}  // namespace
}  // namespace mcsp
