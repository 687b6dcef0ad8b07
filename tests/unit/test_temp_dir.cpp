// support/TempDir: a unique, empty directory per instance, removed with its contents at the end of
// its scope; a moved-from TempDir removes nothing.
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <utility>

namespace flexwave::test {
namespace {

namespace fs = std::filesystem;

TEST(TempDir, TwoOfTheSameNameAreDistinctEmptyDirectories) {
  const TempDir a("same-name");
  const TempDir b("same-name");
  EXPECT_NE(a.path(), b.path());
  for (const TempDir* d : {&a, &b}) {
    EXPECT_TRUE(fs::is_directory(d->path()));
    EXPECT_TRUE(fs::is_empty(d->path()));
    EXPECT_EQ(d->path().parent_path(), fs::temp_directory_path());
    EXPECT_EQ(d->path().filename().string().rfind("flexwave-test-same-name-", 0), 0u);
  }
}

TEST(TempDir, RemovesItsContentsAtTheEndOfItsScope) {
  fs::path kept;
  {
    const TempDir d("remove");
    kept = d.path();
    fs::create_directories(d.path() / "sub" / "deeper");
    std::ofstream(d.path() / "sub" / "deeper" / "file.txt") << "x";
    ASSERT_TRUE(fs::exists(kept / "sub" / "deeper" / "file.txt"));
  }
  EXPECT_FALSE(fs::exists(kept));
}

TEST(TempDir, MoveHandsOverTheDirectory) {
  fs::path kept;
  {
    TempDir outer("move");
    kept = outer.path();
    {
      TempDir inner(std::move(outer));
      EXPECT_EQ(inner.path(), kept);
      EXPECT_TRUE(outer.path().empty());  // the moved-from state
    }
    EXPECT_FALSE(fs::exists(kept));  // removed by inner, not by the moved-from outer
    TempDir other("move-assigned");
    const fs::path other_path = other.path();
    outer = std::move(other);  // outer held nothing; now owns other's directory
    EXPECT_EQ(outer.path(), other_path);
    kept = other_path;
  }
  EXPECT_FALSE(fs::exists(kept));
}

}  // namespace
}  // namespace flexwave::test
