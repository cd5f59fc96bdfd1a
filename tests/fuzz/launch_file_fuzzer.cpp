// libFuzzer target: the launch-file reader (helix-launch's loader: XML, schema, args, substitutions,
// includes, conditions) on arbitrary bytes. Nothing is started: the plan is built and dropped.
#include "launch_file.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const fs::path& work_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("helix-fuzz-launch-" + std::to_string(::getpid()));
    fs::create_directories(d);
    // The seeds' include target, so that <include file="included.launch.xml"> resolves beside the input.
    fs::copy_file(HELIX_SOURCE_DIR "/tests/fuzz/launch_seeds/included.launch.xml", d / "included.launch.xml",
                  fs::copy_options::overwrite_existing);
    std::atexit([] { std::error_code ec; fs::remove_all(work_dir(), ec); });
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path input = work_dir() / "input.launch.xml";
  std::ofstream(input, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  helix::launch::LoadContext context;
  context.repo_dir = HELIX_SOURCE_DIR;
  context.bin_dir = work_dir().string();
  context.overrides = {{"rate", "100Hz"}};
  helix::launch::LaunchPlan plan;
  helix::launch::Errors errors;
  helix::launch::load_launch_file(input.string(), context, plan, errors);
  return 0;
}
