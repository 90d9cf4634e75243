#include "facet/core/file_io.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"
#include "support/temp_dir.hpp"

namespace facet {
namespace {

using facet::testing::TempDir;

std::vector<std::uint8_t> bytes(const std::string& s) {
  return {s.begin(), s.end()};
}

TEST(FileIo, ReadsWholeFiles) {
  TempDir dir;
  const std::string path = dir.write("a.bin", std::string("x\0y", 3));
  EXPECT_EQ(read_file(path), bytes(std::string("x\0y", 3)));
  EXPECT_TRUE(read_file(dir.write("empty", "")).empty());
}

TEST(FileIo, ReadErrorsNameTheFile) {
  TempDir dir;
  try {
    read_file(dir.file("missing.png"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_NE(std::string(e.what()).find("missing.png: cannot open"), std::string::npos);
  }
  try {
    read_file(dir.path());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_NE(std::string(e.what()).find("Is a directory"), std::string::npos) << e.what();
  }
  try {
    read_file(dir.write("big", std::string(100, 'a')), 99);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    EXPECT_NE(std::string(e.what()).find("limit of 99"), std::string::npos) << e.what();
  }
}

TEST(FileIo, AtomicWriteReplacesAndLeavesNoTemporary) {
  TempDir dir;
  const std::string path = dir.write("out.ppm", "old contents");
  write_file_atomic(path, bytes("new"));
  EXPECT_EQ(read_file(path), bytes("new"));
  EXPECT_EQ(dir.listing(), "out.ppm");
}

TEST(FileIo, FailedWriteLeavesNothingBehind) {
  TempDir dir;
  EXPECT_THROW(write_file_atomic(dir.file("no/such/dir/out.png"), bytes("x")), Error);
  EXPECT_EQ(dir.listing(), "");
  // The target is a directory: rename fails, the temporary is removed, the directory survives.
  std::filesystem::create_directory(dir.file("target"));
  try {
    write_file_atomic(dir.file("target"), bytes("x"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
  }
  EXPECT_EQ(dir.listing(), "target");
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("target")));
}

}  // namespace
}  // namespace facet
