// The search path of referenced files (search_path.hpp): inflow_models.xml beside the configuration wins,
// then the directories of HELIX_CONFIG_PATH in order, then the shipped config/; none of them is an error
// at the configuration's <rotor> that needs the file, listing every place looked in.
#include "helix/config/search_path.hpp"
#include "test_support.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace helix::config::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kPumaRotorLine = 77;  // <rotor name="main" ...> in config/puma.xml

// A fresh empty directory, removed at the end of the test.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name) {
    char tmpl[] = "/tmp/helix_search_path.XXXXXX";
    path = fs::path(::mkdtemp(tmpl)) / name;
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path.parent_path()); }
  std::string copy(const std::string& from, const std::string& name) const {
    fs::copy_file(from, path / name);
    return (path / name).string();
  }
};

// An inflow file that gives every rotor uniform inflow (1 state), unlike the shipped one (Pitt-Peters,
// 3 states), so that which file was read shows in the loaded model.
constexpr int kUniformStates = 1;
constexpr int kShippedStates = 3;
std::string write_uniform_inflow(const TempDir& dir) {
  const std::string path = (dir.path / "inflow_models.xml").string();
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<inflow_models>\n  <default>\n    <uniform/>\n  </default>\n"
                         "</inflow_models>\n";
  return path;
}

TEST(SearchPath, BesideTheConfigurationFirst) {
  TempDir config("aircraft"), other("other");
  const std::string puma = config.copy(config_path("puma.xml"), "puma.xml");
  const std::string beside = write_uniform_inflow(config);
  write_uniform_inflow(other);
  const FoundFile f = find_referenced_file("inflow_models.xml", puma, {{other.path.string()}, shipped_config_dir()});
  EXPECT_EQ(f.path, beside);
  EXPECT_EQ(f.where, FoundIn::BesideConfig);
  ASSERT_EQ(f.looked_in.size(), 1u);
  const LoadResult r = load_aircraft(puma, "", {{other.path.string()}, shipped_config_dir()});
  ASSERT_TRUE(r.config.has_value());
  EXPECT_EQ(r.config->inflow_file, beside);
  EXPECT_EQ(r.config->inflow_found_in, FoundIn::BesideConfig);
  EXPECT_EQ(r.config->params.rotors[0].inflow.state_count, kUniformStates);
}

TEST(SearchPath, ConfigPathDirectoriesInOrder) {
  TempDir config("aircraft"), empty("empty"), first("first"), second("second");
  const std::string puma = config.copy(config_path("puma.xml"), "puma.xml");
  const std::string wanted = write_uniform_inflow(first);
  write_uniform_inflow(second);
  const SearchPath search{{empty.path.string(), first.path.string(), second.path.string()}, shipped_config_dir()};
  const FoundFile f = find_referenced_file("inflow_models.xml", puma, search);
  EXPECT_EQ(f.path, wanted);
  EXPECT_EQ(f.where, FoundIn::ConfigPath);
  EXPECT_EQ(f.looked_in, (std::vector<std::string>{(config.path / "inflow_models.xml").string(),
                                                   (empty.path / "inflow_models.xml").string(), wanted}));
  const LoadResult r = load_aircraft(puma, "", search);
  ASSERT_TRUE(r.config.has_value());
  EXPECT_EQ(r.config->params.rotors[0].inflow.state_count, kUniformStates);
}

// HELIX_CONFIG_PATH is read as a ':'-separated list; empty entries are skipped.
TEST(SearchPath, FromTheEnvironment) {
  TempDir config("aircraft"), dir("dir");
  const std::string puma = config.copy(config_path("puma.xml"), "puma.xml");
  const std::string wanted = write_uniform_inflow(dir);
  ASSERT_EQ(setenv("HELIX_CONFIG_PATH", ("::/nonexistent-helix-dir:" + dir.path.string() + ":").c_str(), 1), 0);
  const SearchPath search = SearchPath::from_environment();
  const LoadResult r = load_aircraft(puma);
  unsetenv("HELIX_CONFIG_PATH");
  EXPECT_EQ(search.user_dirs, (std::vector<std::string>{"/nonexistent-helix-dir", dir.path.string()}));
  EXPECT_EQ(search.shipped_dir, shipped_config_dir());
  ASSERT_TRUE(r.config.has_value());
  EXPECT_EQ(r.config->inflow_file, wanted);
  EXPECT_EQ(r.config->inflow_found_in, FoundIn::ConfigPath);
}

// A configuration copied anywhere loads with the shipped inflow models.
TEST(SearchPath, ShippedFolderLast) {
  TempDir config("aircraft");
  const std::string puma = config.copy(config_path("puma.xml"), "puma.xml");
  EXPECT_EQ(shipped_config_dir(), std::string(HELIX_SOURCE_DIR) + "/config");
  const LoadResult r = load_aircraft(puma, "", {{}, shipped_config_dir()});
  ASSERT_TRUE(r.config.has_value()) << (r.errors.empty() ? "" : r.errors[0].to_string());
  EXPECT_EQ(r.config->inflow_file, config_path("inflow_models.xml"));
  EXPECT_EQ(r.config->inflow_found_in, FoundIn::Shipped);
  EXPECT_EQ(r.config->params.rotors[0].inflow.state_count, kShippedStates);
}

// The shipped folder: the compile-time one, else found from the executable in a build tree's bin/.
TEST(SearchPath, ShippedFolderFoundFromTheExecutable) {
  const std::string source = HELIX_SOURCE_DIR;
  EXPECT_EQ(shipped_config_dir_of(source + "/config", "/nowhere/bin/helix-analyze"), source + "/config");
  EXPECT_EQ(shipped_config_dir_of("/nonexistent-helix-config", source + "/build/bin/helix-analyze"), source + "/config");
  EXPECT_EQ(shipped_config_dir_of("/nonexistent-helix-config", "/nowhere/bin/helix-analyze"), "");
  EXPECT_EQ(shipped_config_dir_of("/nonexistent-helix-config", ""), "");
}

// Nowhere: one error at the <rotor> of the configuration, naming every place looked in; nothing loaded.
TEST(SearchPath, MissingIsAnErrorAtTheReferencingLine) {
  TempDir config("aircraft"), dir("dir");
  const std::string puma = config.copy(config_path("puma.xml"), "puma.xml");
  const SearchPath search{{dir.path.string()}, "/nonexistent-helix-shipped"};
  const LoadResult r = load_aircraft(puma, "", search);
  EXPECT_FALSE(r.config.has_value());
  ASSERT_EQ(r.errors.size(), 1u);
  const LoadError& e = r.errors[0];
  EXPECT_EQ(e.file, puma);
  EXPECT_EQ(e.line, kPumaRotorLine);
  EXPECT_EQ(e.path, "propulsion/rotor[main]");
  for (const fs::path& place : {config.path, dir.path, fs::path("/nonexistent-helix-shipped")})
    EXPECT_NE(e.message.find((place / "inflow_models.xml").string()), std::string::npos) << e.message;
  EXPECT_NE(e.to_string().find(puma + ":77: propulsion/rotor[main]: needs inflow_models.xml"), std::string::npos)
      << e.to_string();
  // Without a shipped folder the message says so.
  const LoadResult none = load_aircraft(puma, "", {{}, ""});
  ASSERT_EQ(none.errors.size(), 1u);
  EXPECT_NE(none.errors[0].message.find("no shipped config/ folder found"), std::string::npos) << none.errors[0].message;
}

// A file named with --inflow is used as given, never searched for; a missing one is an error of that file.
TEST(SearchPath, NamedFileIsNotSearched) {
  TempDir config("aircraft");
  const std::string puma = config.copy(config_path("puma.xml"), "puma.xml");
  const std::string missing = (config.path / "no_such_inflow.xml").string();
  const LoadResult r = load_aircraft(puma, missing, {{}, shipped_config_dir()});
  EXPECT_FALSE(r.config.has_value());
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].file, missing);
  EXPECT_EQ(r.errors[0].to_string(), missing + ": xml: cannot open the file: No such file or directory");
}

}  // namespace
}  // namespace helix::config::testing
