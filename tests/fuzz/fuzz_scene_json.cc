// Feeds .json scene files to Scene::read (nlohmann's parser with our
// duplicate-key and located-error handling, then the same entry checks as a
// .prm) and to every module's parse(). Seeds: tests/cli/data/*.json scenes
// and the complete declared tree as deal.II prints it in JSON.
#include "app/scene/heartloop_parameters.h"
#include "solver/core/input_error.h"
#include "solver/core/scene.h"
#include "tests/fuzz/fuzz_support.h"
#include "tests/fuzz/scene_fuzzing.h"

#include <deal.II/base/parameter_handler.h>

#include <cstdint>
#include <fstream>

namespace fs = std::filesystem;

extern "C" int
LLVMFuzzerInitialize(int *, char ***)
{
  fuzz_support::clean_scratch_at_exit();
  if (const fs::path seeds = fuzz_support::seed_folder(); !seeds.empty())
    {
      // {"subsection": {"entry": {"value": ..., "documentation": ...}}}:
      // Scene::read takes the "value" of such an object.
      dealii::ParameterHandler prm;
      app::HeartloopParameters::declare(prm);
      std::ofstream out(seeds / "printed_defaults.json");
      prm.print_parameters(out, dealii::ParameterHandler::JSON);
      std::exit(0);
    }
  return 0;
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  fuzz_support::read_and_parse_scene(
    fuzz_support::input_file("input.json", data, size));
  return 0;
}
