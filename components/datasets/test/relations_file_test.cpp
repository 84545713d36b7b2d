// Finding a CARMEN log's relations: its own name first, else the one file beside it, else none.
#include "datasets/relations_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "temp_files.hpp"

namespace ddslam::datasets {
namespace {

// A fresh directory under the test's temp dir with `files` in it (empty files).
std::string DirWith(const std::string& name, const std::vector<std::string>& files) {
  const std::string dir = ddslam::test_files::TempSubdir("relations_" + name);
  for (const std::string& f : files) std::ofstream(dir + "/" + f) << "\n";
  return dir;
}

TEST(FindRelations, TheLogsOwnNameWinsCompressedOrNot) {
  const std::string dir = DirWith("own", {"intel.clf.gz", "intel.relations.gz", "other.relations"});
  std::string why;
  EXPECT_EQ(FindRelations(dir + "/intel.clf.gz", why), dir + "/intel.relations.gz");
  EXPECT_TRUE(why.empty());
}

TEST(FindRelations, ElseTheOneFileBesideTheLog) {
  const std::string dir = DirWith("beside", {"intel-full.clf.gz", "intel.relations"});
  std::string why;
  EXPECT_EQ(FindRelations(dir + "/intel-full.clf.gz", why), dir + "/intel.relations");
}

TEST(FindRelations, SeveralOthersAreNoneAndSaySo) {
  const std::string dir = DirWith("several", {"log.clf", "a.relations", "b.relations.gz"});
  std::string why;
  EXPECT_EQ(FindRelations(dir + "/log.clf", why), "");
  EXPECT_NE(why.find("2 others lie beside it"), std::string::npos) << why;
  const std::string none = DirWith("none", {"log.clf"});
  why.clear();
  EXPECT_EQ(FindRelations(none + "/log.clf", why), "");
  EXPECT_TRUE(why.empty());
}

}  // namespace
}  // namespace ddslam::datasets
