// The models folder is found at run time: explicit folder, then
// $HANDCTL_MODELS_DIR, then the installed layout next to the executable, then
// the build tree; a failed search names every place tried.
#include "planner/models/models_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "planner/models/hand_loader.hpp"
#include "test_support/scratch_folder.hpp"

namespace planner::models {
namespace {

namespace fs = std::filesystem;

class ModelsDirectory : public ::testing::Test {
 protected:
  test_support::ScratchFolder folder{"models_directory_test"};

  // A folder that passes as a models folder (it has hands/).
  std::string models_folder(const std::string& name) {
    const fs::path path = folder / name;
    fs::create_directories(path / "hands");
    return path.string();
  }
  std::string missing(const std::string& name) { return (folder / name).string(); }
  std::string installed_executable() {
    models_folder("usr/share/handctl/models");
    return (folder / "usr/bin/handctl").string();
  }
  std::string installed_models() { return (folder / "usr/share/handctl/models").string(); }
};

TEST_F(ModelsDirectory, ExplicitFolderComesFirst) {
  const auto search = search_models_directory(
      models_directory_candidates(models_folder("explicit"), models_folder("environment"),
                                  installed_executable(), HAND_DATA_DIR));
  EXPECT_EQ(search.found, models_folder("explicit"));
}

TEST_F(ModelsDirectory, EnvironmentVariableComesBeforeTheInstalledFolder) {
  const auto search = search_models_directory(models_directory_candidates(
      "", models_folder("environment"), installed_executable(), HAND_DATA_DIR));
  EXPECT_EQ(search.found, models_folder("environment"));
}

TEST_F(ModelsDirectory, InstalledFolderIsShareHandctlModelsBesideTheBinaryFolder) {
  const auto search = search_models_directory(
      models_directory_candidates("", "", installed_executable(), HAND_DATA_DIR));
  EXPECT_EQ(search.found, installed_models());
}

TEST_F(ModelsDirectory, BuildTreeIsTheLastResort) {
  const auto search = search_models_directory(models_directory_candidates(
      "", missing("environment"), (folder / "bin/handctl").string(), HAND_DATA_DIR));
  EXPECT_EQ(search.found, std::string(HAND_DATA_DIR));
}

TEST_F(ModelsDirectory, FolderWithoutHandsIsNotAModelsFolder) {
  fs::create_directories(folder / "empty");
  const auto search =
      search_models_directory(models_directory_candidates("", missing("empty"), "", HAND_DATA_DIR));
  EXPECT_EQ(search.found, std::string(HAND_DATA_DIR));
}

TEST_F(ModelsDirectory, ExplicitFolderThatIsNotAModelsFolderIsNotReplacedByAFallback) {
  const auto search =
      search_models_directory(models_directory_candidates(missing("typo"), "", "", HAND_DATA_DIR));
  EXPECT_FALSE(search.found);
  EXPECT_NE(search.error_message().find("models_dir " + missing("typo")), std::string::npos)
      << search.error_message();
}

TEST_F(ModelsDirectory, FailedSearchNamesEveryPlaceTried) {
  const auto search = search_models_directory(models_directory_candidates(
      "", missing("environment"), (folder / "bin/handctl").string(), missing("build")));
  ASSERT_FALSE(search.found);
  const std::string message = search.error_message();
  for (const std::string& part :
       {std::string("models_dir (not set)"), "$HANDCTL_MODELS_DIR " + missing("environment"),
        "installed " + (folder / "share/handctl/models").string(),
        "build tree " + missing("build")}) {
    EXPECT_NE(message.find(part), std::string::npos) << message << "\nmissing: " << part;
  }
}

TEST_F(ModelsDirectory, ThisProcessFindsAModelsFolder) {
  // The build-tree fallback (or $HANDCTL_MODELS_DIR) serves the tests, also
  // under qemu-user for the cross builds.
  const auto search = find_models_directory();
  EXPECT_TRUE(search.found) << search.error_message();
}

TEST_F(ModelsDirectory, BuiltInHandLoadsFromAnInstalledLayout) {
  installed_executable();
  fs::copy(std::string(HAND_DATA_DIR) + "/hands/barrett", installed_models() + "/hands/barrett",
           fs::copy_options::recursive);
  const HandModel hand = load_hand("barrett", PackagePath::default_path(installed_models()));
  EXPECT_EQ(hand.description().source, installed_models() + "/hands/barrett/barrett.yaml");
  EXPECT_EQ(hand.dof_count(), 4U);
}

TEST_F(ModelsDirectory, BuiltInHandWithoutModelsFolderNamesThePlacesTried) {
  try {
    load_hand("barrett", PackagePath::default_path(missing("nowhere")));
    ADD_FAILURE() << "expected an error";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("built-in hand 'barrett'"), std::string::npos) << message;
    EXPECT_NE(message.find("models_dir " + missing("nowhere")), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace planner::models
