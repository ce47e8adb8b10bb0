// Feeds JSON circulation state files to read_state_file (the `circulation/
// initial state file` a scene may name; the 0D run's final_state.json read
// back). Seeds: tests/cli/data/*state*.json and one written by
// write_state_file.
#include "solver/circulation/state_file.h"
#include "solver/core/input_error.h"
#include "tests/fuzz/fuzz_support.h"

#include <cstdint>

namespace fs = std::filesystem;

extern "C" int
LLVMFuzzerInitialize(int *, char ***)
{
  fuzz_support::clean_scratch_at_exit();
  if (const fs::path seeds = fuzz_support::seed_folder(); !seeds.empty())
    {
      solver::circulation::CirculationState state;
      for (unsigned i = 0; i < state.n_components; ++i)
        state[i] = 10.0 + i / 3.0;
      solver::circulation::write_state_file(seeds / "written.json", state, 0.8);
      std::exit(0);
    }
  return 0;
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  const fs::path file = fuzz_support::input_file("state.json", data, size);
  try
    {
      solver::circulation::read_state_file(file);
    }
  catch (const solver::core::InputError &)
    {
      // the documented refusal
    }
  return 0;
}
