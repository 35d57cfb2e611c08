#include "core/paths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace tierlint {
namespace {
namespace fs = std::filesystem;

class IsWithinFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("tierlint_paths_" + std::to_string(::getpid()));
    fs::create_directories(root_ / "repo" / "sub");
    fs::create_directories(root_ / "repo-other");
    std::ofstream(root_ / "repo-other" / "x.glsl") << "x";
    fs::create_symlink(root_ / "repo-other", root_ / "repo" / "escape");
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(IsWithinFolderTest, ComparesWholeComponents) {
  EXPECT_TRUE(IsWithinFolder(root_ / "repo" / "sub" / "a.frag", root_ / "repo"));
  EXPECT_TRUE(IsWithinFolder(root_ / "repo", root_ / "repo"));
  EXPECT_TRUE(IsWithinFolder(root_ / "repo" / "sub", root_ / "repo" / ""));
  // A sibling whose name starts with the folder's is not inside it.
  EXPECT_FALSE(IsWithinFolder(root_ / "repo-other" / "x.glsl", root_ / "repo"));
}

TEST_F(IsWithinFolderTest, ResolvesDotDotAndSymlinks) {
  EXPECT_FALSE(IsWithinFolder(root_ / "repo" / "sub" / ".." / ".." / "repo-other" / "x.glsl",
                              root_ / "repo"));
  EXPECT_TRUE(IsWithinFolder(root_ / "repo" / "sub" / ".." / "a.frag", root_ / "repo"));
  // Through a symlinked folder that points out of the tree.
  EXPECT_FALSE(IsWithinFolder(root_ / "repo" / "escape" / "x.glsl", root_ / "repo"));
  EXPECT_TRUE(IsWithinFolder(root_ / "repo" / "escape" / "x.glsl", root_ / "repo-other"));
}

}  // namespace
}  // namespace tierlint
