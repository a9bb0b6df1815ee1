// StagedFolder: outputs appear in the folder only on Commit, whole; without it nothing is left
// behind (not the partial folder, not a folder the run made); a path that is a file is refused
// by the option's name; a commit replaces older files and folders of the same names.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/core/staged_folder.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;

class StagedFolderTest : public test::ScratchFolderTest {};

void Write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST_F(StagedFolderTest, NothingIsVisibleBeforeCommitAndAllAfter) {
  const fs::path out = folder_ / "out";
  StagedFolder staged(out, "-o");
  fs::create_directories(staged.partial_dir() / "masks");
  Write(staged.partial_dir() / "masks" / "a.png", "mask");
  Write(staged.partial_dir() / "dome.exr", "dome");
  Write(staged.partial_dir() / "report.json", "{}");
  EXPECT_FALSE(fs::exists(out / "dome.exr"));
  staged.Commit("report.json");
  EXPECT_EQ(Read(out / "dome.exr"), "dome");
  EXPECT_EQ(Read(out / "masks" / "a.png"), "mask");
  EXPECT_EQ(Read(out / "report.json"), "{}");
  EXPECT_FALSE(fs::exists(staged.partial_dir()));
}

TEST_F(StagedFolderTest, WithoutCommitTheFolderItMadeIsGone) {
  const fs::path out = folder_ / "new" / "out";
  {
    StagedFolder staged(out, "-o");
    Write(staged.partial_dir() / "dome.exr", "half");
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(StagedFolderTest, WithoutCommitAnOlderRunsFilesStayAsTheyWere) {
  const fs::path out = folder_ / "out";
  fs::create_directories(out);
  Write(out / "dome.exr", "old");
  {
    StagedFolder staged(out, "-o");
    Write(staged.partial_dir() / "dome.exr", "half");
  }
  EXPECT_EQ(Read(out / "dome.exr"), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
}

TEST_F(StagedFolderTest, CommitReplacesFilesAndFoldersOfTheSameName) {
  const fs::path out = folder_ / "out";
  fs::create_directories(out / "masks");
  Write(out / "masks" / "stale.png", "stale");
  Write(out / "dome.exr", "old");
  StagedFolder staged(out, "--out");
  fs::create_directories(staged.partial_dir() / "masks");
  Write(staged.partial_dir() / "masks" / "a.png", "new mask");
  Write(staged.partial_dir() / "dome.exr", "new");
  staged.Commit();
  EXPECT_EQ(Read(out / "dome.exr"), "new");
  EXPECT_FALSE(fs::exists(out / "masks" / "stale.png"));
  EXPECT_EQ(Read(out / "masks" / "a.png"), "new mask");
}

TEST_F(StagedFolderTest, APathThatIsAFileIsRefusedByTheOptionsName) {
  const fs::path file = folder_ / "taken";
  Write(file, "x");
  try {
    StagedFolder staged(file, "--out");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--out " + file.string() + ": exists and is not a folder"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(Read(file), "x");
}

}  // namespace
}  // namespace skydome
