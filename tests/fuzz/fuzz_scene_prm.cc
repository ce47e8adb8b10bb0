// Feeds .prm scene files to Scene::read (our own line scanner: subsection,
// set, end, include, comments, continuation) and then to every module's
// parse(), as `heartloop run SCENE` does first: the input every user writes.
// Seeds: scenes/*.prm, tests/cli/data/*.prm and the complete printed scene.
#include "app/scene/heartloop_parameters.h"
#include "solver/core/input_error.h"
#include "solver/core/scene.h"
#include "tests/fuzz/fuzz_support.h"
#include "tests/fuzz/scene_fuzzing.h"

#include <cstdint>
#include <fstream>

namespace fs = std::filesystem;

extern "C" int
LLVMFuzzerInitialize(int *, char ***)
{
  fuzz_support::clean_scratch_at_exit();
  if (const fs::path seeds = fuzz_support::seed_folder(); !seeds.empty())
    {
      solver::core::Scene scene(app::HeartloopParameters::declare);
      std::ofstream       out(seeds / "printed_defaults.prm");
      scene.print(out);
      std::exit(0);
    }
  // The project's scenes beside the input, so that an `include` resolves.
  for (const auto &entry :
       fs::directory_iterator(HEARTLOOP_SOURCE_DIR "/scenes"))
    fs::copy_file(entry.path(),
                  fuzz_support::scratch() / entry.path().filename(),
                  fs::copy_options::overwrite_existing);
  return 0;
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  fuzz_support::read_and_parse_scene(
    fuzz_support::input_file("input.prm", data, size));
  return 0;
}
