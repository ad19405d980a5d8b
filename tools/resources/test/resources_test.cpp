#include "resources.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace uavcov::tools {
namespace {

namespace fs = std::filesystem;

constexpr const char* kVariable = "UAVCOV_RESOURCES_TEST_PATH";

// A fake prefix in a fresh temporary folder: <prefix>/bin and its data folder, laid out as
// GNUInstallDirs configured this build.
class FakePrefix : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/uavcov-resources-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    prefix = pattern;
    bin = prefix / "bin";
    data = (bin / UAVCOV_DATA_FROM_BIN).lexically_normal();
    fs::create_directories(bin);
    fs::create_directories(data / "plot");
    std::ofstream(data / "plot" / "script.py") << "# plot\n";
    unsetenv(kVariable);
  }
  void TearDown() override {
    unsetenv(kVariable);
    fs::remove_all(prefix);
  }
  fs::path prefix, bin, data;
};

TEST_F(FakePrefix, DataFolderIsShareUavcovBesideBin) {
  // GIVEN the default GNUInstallDirs layout (bin/, share/)
  // THEN the data folder of <prefix>/bin is <prefix>/share/uavcov
  if (std::string(UAVCOV_DATA_FROM_BIN) != "../share/uavcov") {
    GTEST_SKIP() << "configured with another CMAKE_INSTALL_BINDIR or DATADIR";
  }
  EXPECT_EQ(data_folder("/opt/x/bin"), fs::path("/opt/x/share/uavcov"));
  EXPECT_EQ(data_folder("/opt/x/bin/"), fs::path("/opt/x/share/uavcov"));
}

TEST_F(FakePrefix, FindsAShippedFileBesideTheExecutable) {
  EXPECT_EQ(shipped_path("plot/script.py", kVariable, bin), data / "plot" / "script.py");
  EXPECT_EQ(shipped_path("plot", kVariable, bin), data / "plot");
}

TEST_F(FakePrefix, MissingFileNamesWhereItLookedAndTheVariable) {
  try {
    shipped_path("scenarios", kVariable, bin);
    FAIL() << "expected ResourceError";
  } catch (const ResourceError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((data / "scenarios").string()), std::string::npos) << what;
    EXPECT_NE(what.find(kVariable), std::string::npos) << what;
  }
}

TEST_F(FakePrefix, VariableOverridesTheLayout) {
  // GIVEN the variable names an existing file elsewhere
  const fs::path other = prefix / "elsewhere.py";
  std::ofstream(other) << "# other\n";
  setenv(kVariable, other.c_str(), 1);
  // THEN that file is used, even where the layout has one too
  EXPECT_EQ(shipped_path("plot/script.py", kVariable, bin), other);
  // AND an empty variable means unset
  setenv(kVariable, "", 1);
  EXPECT_EQ(shipped_path("plot/script.py", kVariable, bin), data / "plot" / "script.py");
}

TEST_F(FakePrefix, VariableNamingNothingIsAnError) {
  setenv(kVariable, (prefix / "missing").c_str(), 1);
  EXPECT_THROW(shipped_path("plot/script.py", kVariable, bin), ResourceError);
}

TEST(BuildTree, ShipsTheScenariosAndThePlotScriptBesideItsExecutables) {
  // The test binary sits in <build>/bin like every executable: the build tree's share/uavcov
  // must hold what an installed prefix holds.
  const fs::path bin = executable_folder();
  EXPECT_TRUE(fs::is_regular_file(shipped_path("scenarios/fig9.yaml", kVariable, bin)));
  EXPECT_TRUE(fs::is_regular_file(shipped_path("scenarios/dem/valley.asc", kVariable, bin)));
  EXPECT_TRUE(fs::is_regular_file(shipped_path("plot/uavcov_plot.py", kVariable, bin)));
  EXPECT_TRUE(fs::is_regular_file(shipped_path("idl/uavcov.idl", kVariable, bin)));
}

}  // namespace
}  // namespace uavcov::tools
