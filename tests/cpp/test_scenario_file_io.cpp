// Atomic writes: a failed write leaves nothing behind and changes nothing.

#include <gtest/gtest.h>

#include <filesystem>

#include "terraclean/scenario/examples.hpp"
#include "terraclean/scenario/file_io.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/problem.hpp"

namespace terraclean::scenario {
namespace {

namespace fs = std::filesystem;

class FileIo : public testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("terraclean-file-io-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" + testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(folder_), fs::directory_iterator())); }
  fs::path folder_;
};

TEST_F(FileIo, WriteThenReadBack) {
  const std::string path = (folder_ / "a.txt").string();
  write_file_atomically(path, "first");
  write_file_atomically(path, "second");
  EXPECT_EQ(read_file(path), "second");
  EXPECT_EQ(entries(), 1u);  // no temporary left
}

TEST_F(FileIo, FailedWriteLeavesNothing) {
  EXPECT_THROW(write_file_atomically((folder_ / "missing" / "a.txt").string(), "x"), std::runtime_error);
  EXPECT_EQ(entries(), 0u);
  EXPECT_THROW(read_file((folder_ / "nothing.json").string()), std::runtime_error);
  EXPECT_THROW(read_file(folder_.string()), std::runtime_error);
}

TEST_F(FileIo, SavingAnInvalidScenarioWritesNothing) {
  const std::string path = (folder_ / "s.json").string();
  write_file_atomically(path, "old");
  Scenario scenario = parse_scenario(find_example("kegelring")->json);
  scenario.objects[0].radius = -1.0;
  EXPECT_THROW(save_scenario(scenario, path), ScenarioError);
  EXPECT_EQ(read_file(path), "old");
  scenario.objects[0].radius = 0.035;
  save_scenario(scenario, path);
  EXPECT_EQ(dump_scenario(load_scenario(path)), dump_scenario(scenario));
  EXPECT_EQ(entries(), 1u);
}

}  // namespace
}  // namespace terraclean::scenario
