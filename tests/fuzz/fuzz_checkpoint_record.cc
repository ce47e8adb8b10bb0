// Feeds the run's records of a checkpoint to read_run_record, what
// `heartloop run SCENE --resume RUN_DIR` reads before anything else: the
// resolved scene it compares, run.json and the named binary records of
// records.bin (BinaryReader). One input holds the three files:
//   scene.resolved.prm, "\n=====\n", run.json, records.bin (from its magic
//   "HLCKPT01"); without the separator the scene is empty.
// The same scene is passed as this run's, so the comparison passes and the
// records are reached. Seeds: a checkpoint written by write_run_record.
#include "app/run/checkpoint_record.h"
#include "solver/core/input_error.h"
#include "tests/fuzz/fuzz_support.h"

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string_view>

namespace fs = std::filesystem;

namespace
{
  constexpr std::string_view separator = "\n=====\n";
  constexpr std::string_view magic     = "HLCKPT01";

  void
  write_seed(const fs::path &file)
  {
    app::CoupledRunRecord record;
    record.step  = 3;
    record.frame = 1;
    for (unsigned i = 0; i < 3; ++i)
      {
        record.trace.time.push_back(1e-3 * i);
        record.trace.states.emplace_back();
        record.trace.states.back()[1] = 80 - i;
        record.trace.pressures.push_back({1, 2, 3, 4});
        record.trace.flows.push_back({5, 6, 7, 8});
        record.trace.blood_volume.push_back(600);
        record.wall.push_back({});
      }
    record.series          = {{0.001, "vtu/mechanics_0000.pvtu"}};
    record.steps           = nlohmann::ordered_json::array({{{"newton", 3}}});
    record.report          = {{"steps", 3}};
    record.coarse_vertices = {{0, 0, 0}, {1e-3, 0, 0}};
    const std::string scene =
      "subsection time\n  set number of beats = 1\nend\n"
      "subsection coupling\n  set enabled = true\nend\n";
    const fs::path folder = fuzz_support::scratch() / "seed";
    fs::create_directories(folder);
    app::write_run_record(folder, record, scene, 1, 0.003);
    std::ostringstream out;
    out << scene << separator << std::ifstream(folder / "run.json").rdbuf()
        << std::ifstream(folder / "records.bin", std::ios::binary).rdbuf();
    std::ofstream(file, std::ios::binary) << out.str();
  }
} // namespace

extern "C" int
LLVMFuzzerInitialize(int *, char ***)
{
  fuzz_support::clean_scratch_at_exit();
  if (const fs::path seeds = fuzz_support::seed_folder(); !seeds.empty())
    {
      write_seed(seeds / "written.checkpoint");
      std::exit(0);
    }
  return 0;
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  const std::string_view input(reinterpret_cast<const char *>(data), size);
  const std::size_t      cut = input.find(separator);
  const std::string_view scene =
    cut == std::string_view::npos ? std::string_view() : input.substr(0, cut);
  const std::string_view rest    = cut == std::string_view::npos
                                     ? input
                                     : input.substr(cut + separator.size());
  const std::size_t      records = std::min(rest.find(magic), rest.size());
  const fs::path         folder  = fuzz_support::scratch();
  const auto             write = [&](const char *name, std::string_view part) {
    fuzz_support::write_file(folder / name,
                             reinterpret_cast<const std::uint8_t *>(
                               part.data()),
                             part.size());
  };
  write("scene.resolved.prm", scene);
  write("run.json", rest.substr(0, records));
  write("records.bin", rest.substr(records));
  try
    {
      app::read_run_record(folder, std::string(scene), 1);
    }
  catch (const solver::core::InputError &)
    {
      // the documented refusal
    }
  return 0;
}
