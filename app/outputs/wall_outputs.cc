// LFS, WT, activation and stress outputs of the coupled run; report.md.
#include "app/outputs/wall_outputs.h"

#include "solver/io/atomic_file.h"

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace app
{
  namespace fs = std::filesystem;
  using solver::circulation::CirculationState;

  std::pair<double, double>
  total_activation_time(const solver::ep::MonodomainSolver &ep)
  {
    const auto    &times = ep.activation_time();
    const MPI_Comm comm  = ep.dof_handler().get_communicator();
    double         first = std::numeric_limits<double>::max(), last = -first;
    double         reached = 0, total = 0;
    for (const auto dof : ep.dof_handler().locally_owned_dofs())
      {
        total += 1;
        if (times[dof] < 0)
          continue;
        reached += 1;
        first = std::min(first, times[dof]);
        last  = std::max(last, times[dof]);
      }
    first   = dealii::Utilities::MPI::min(first, comm);
    last    = dealii::Utilities::MPI::max(last, comm);
    reached = dealii::Utilities::MPI::sum(reached, comm);
    total   = dealii::Utilities::MPI::sum(total, comm);
    return {reached > 0 ? last - first : 0.0, reached / total};
  }

  nlohmann::ordered_json
  wall_biomarkers_json(const solver::circulation::CirculationTrace &trace,
                       const WallTrace                             &wall,
                       const unsigned                               n_per_beat,
                       const std::pair<double, double>              activation)
  {
    // The last complete beat, or the whole run if shorter.
    const std::size_t n           = wall.size();
    const std::size_t beats       = n_per_beat > 0 ? (n - 1) / n_per_beat : 0;
    const std::size_t begin       = beats > 0 ? (beats - 1) * n_per_beat : 0;
    const std::size_t end         = beats > 0 ? begin + n_per_beat + 1 : n;
    std::size_t       end_systole = begin;
    for (std::size_t k = begin; k < end; ++k)
      if (trace.states[k][CirculationState::V_LV] <
          trace.states[end_systole][CirculationState::V_LV])
        end_systole = k;
    const auto change =
      solver::analysis::shortening_and_thickening(wall, begin, end_systole);

    nlohmann::ordered_json stress;
    const char            *names[3] = {"S_ff", "S_ss", "S_nn"};
    for (unsigned a = 0; a < 3; ++a)
      {
        double peak_mean = -std::numeric_limits<double>::max(),
               lowest = std::numeric_limits<double>::max(), highest = -lowest;
        for (std::size_t k = begin; k < end; ++k)
          {
            peak_mean = std::max(peak_mean, wall[k].stress[a][0]);
            lowest    = std::min(lowest, wall[k].stress[a][1]);
            highest   = std::max(highest, wall[k].stress[a][2]);
          }
        stress[names[a]] = {{"peak_mean_kPa", peak_mean},
                            {"min_kPa", lowest},
                            {"max_kPa", highest}};
      }
    return {{"beat_start_s", trace.time[begin]},
            {"end_systole_s", trace.time[end_systole]},
            {"apico_basal_length_mm",
             {wall[begin].apico_basal_length,
              wall[end_systole].apico_basal_length}},
            {"base_height_mm",
             {wall[begin].base_height, wall[end_systole].base_height}},
            {"apex_height_mm",
             {wall[begin].apex_height, wall[end_systole].apex_height}},
            {"wall_thickness_mm",
             {wall[begin].wall_thickness, wall[end_systole].wall_thickness}},
            {"LFS_percent", change.lfs_percent},
            {"WT_paper_percent", change.wt_paper_percent},
            {"WT_clinical_percent", change.wt_clinical_percent},
            {"total_activation_time_ms", activation.first},
            {"activated_fraction", activation.second},
            {"stress", stress}};
  }

  void
  write_wall_csv(const solver::circulation::CirculationTrace &trace,
                 const WallTrace                             &wall,
                 const fs::path                              &file)
  {
    solver::io::AtomicFile out(file);
    out.stream() << "t [s],apico-basal length [mm],base height [mm],"
                    "LV apex height [mm],LV wall thickness [mm]";
    for (const char *s : {"S_ff", "S_ss", "S_nn"})
      for (const char *stat : {"mean", "min", "max"})
        out.stream() << ',' << s << ' ' << stat << " [kPa]";
    out.stream() << '\n';
    for (std::size_t k = 0; k < wall.size(); ++k)
      {
        out.stream() << trace.time[k] << ',' << wall[k].apico_basal_length
                     << ',' << wall[k].base_height << ',' << wall[k].apex_height
                     << ',' << wall[k].wall_thickness;
        for (const auto &s : wall[k].stress)
          for (const double v : s)
            out.stream() << ',' << v;
        out.stream() << '\n';
      }
    out.commit();
  }

  std::string
  periodicity_line(const nlohmann::ordered_json &biomarkers)
  {
    const unsigned beats = biomarkers.value("completed_beats", 0u);
    if (!biomarkers.contains("beat_to_beat_relative_change"))
      return beats == 1
               ? "Periodicity: one complete beat, the first after the "
                 "inflation: not yet a periodic state (run at least two "
                 "beats, or the limit-cycle procedure)."
               : "Periodicity: no complete beat.";
    const auto &change = biomarkers["beat_to_beat_relative_change"];
    char        line[256];
    std::snprintf(line,
                  sizeof line,
                  "Periodicity: beat %u against beat %u, relative change of "
                  "EDV / ESV: LV %.2f %% / %.2f %%, RV %.2f %% / %.2f %% "
                  "(limit cycle, every change below 0.1 %%: %s).",
                  beats,
                  beats - 1,
                  100 * change["LV"]["EDV"].get<double>(),
                  100 * change["LV"]["ESV"].get<double>(),
                  100 * change["RV"]["EDV"].get<double>(),
                  100 * change["RV"]["ESV"].get<double>(),
                  biomarkers.value("limit_cycle_reached", false)
                    ? "reached"
                    : "not reached");
    return line;
  }

  void
  write_report(const nlohmann::ordered_json &biomarkers,
               const fs::path               &folder,
               const std::string            &end_systole_frame)
  {
    // Paper Table 1 (tab:EM_comparison): literature values and the paper's
    // own baseline result.
    struct Row
    {
      const char *name, *unit, *literature;
      double      paper;
      double      ours;
    };
    const auto value = [&](const char *ventricle, const char *key) {
      return biomarkers.contains("last_beat")
               ? biomarkers["last_beat"][ventricle][key].get<double>()
               : std::nan("");
    };
    const auto &tissue = biomarkers["tissue"];
    const Row   rows[] = {
        {"EDV_LV", "mL", "142 ± 21", 137, value("LV", "EDV_mL")},
        {"EDV_RV", "mL", "144 ± 23", 138, value("RV", "EDV_mL")},
        {"ESV_LV", "mL", "47 ± 10", 48, value("LV", "ESV_mL")},
        {"ESV_RV", "mL", "50 ± 14", 49, value("RV", "ESV_mL")},
        {"EF_LV", "%", "67 ± 5", 66, value("LV", "EF_percent")},
        {"EF_RV", "%", "67 ± 8", 65, value("RV", "EF_percent")},
        {"P_LV", "mmHg", "119 ± 13", 117, value("LV", "peak_pressure_mmHg")},
        {"P_RV", "mmHg", "35 ± 11", 35, value("RV", "peak_pressure_mmHg")},
        {"LFS", "%", "13-21", 21, tissue["LFS_percent"].get<double>()},
        {"WT, paper's (T - T0)/T",
         "%",
         "-",
         41,
         tissue["WT_paper_percent"].get<double>()},
        {"WT, clinical (T - T0)/T0",
         "%",
         "18-100",
         std::nan(""),
         tissue["WT_clinical_percent"].get<double>()}};

    std::ostringstream md;
    md << "# Coupled 3D-0D run: " << biomarkers["scene"].get<std::string>()
       << "\n\n"
       << "Biomarkers of the "
       << (biomarkers.contains("last_beat") ? "last complete heartbeat"
                                            : "run (no complete heartbeat)")
       << " beside the paper's Table 1 (Piersanti et al. 2022: literature "
          "values and their baseline simulation). EDV/ESV are the extreme "
          "volumes of the beat; LFS = (L0 - L)/L0 and the wall thickening "
          "as the paper prints it, (T - T0)/T, and as its literature range "
          "is defined, (T - T0)/T0, with L, T at end systole (the LV "
          "volume's minimum, the end of ejection: the paper's 0.35 s; t = "
       << tissue["end_systole_s"].get<double>() << " s).\n\n"
       << "| biomarker | unit | literature | paper | this run |\n"
       << "|---|---|---|---|---|\n";
    for (const Row &row : rows)
      {
        char ours[32];
        std::snprintf(ours, sizeof ours, "%.1f", row.ours);
        md << "| " << row.name << " | " << row.unit << " | " << row.literature
           << " | ";
        if (std::isnan(row.paper))
          md << "-";
        else
          md << row.paper;
        md << " | " << ours << " |\n";
      }
    char activation[128];
    std::snprintf(activation,
                  sizeof activation,
                  "%.0f ms (paper: 120 ms), %.1f %% of the EP nodes activated",
                  tissue["total_activation_time_ms"].get<double>(),
                  100 * tissue["activated_fraction"].get<double>());
    md << "\n" << periodicity_line(biomarkers) << "\n";
    if (biomarkers.contains("last_beat"))
      {
        // The sawtooth of a lagging coupling (docs/coupling.md).
        const auto &a = biomarkers["last_beat"]["pressure_alternation_mmHg"];
        char        line[256];
        std::snprintf(line,
                      sizeof line,
                      "\nStep-to-step alternation of the pressures [mmHg]: "
                      "p_LV %.2f in ejection, %.2f in filling; p_RV %.2f in "
                      "ejection, %.2f in filling.\n",
                      a["LV"]["ejection"].get<double>(),
                      a["LV"]["filling"].get<double>(),
                      a["RV"]["ejection"].get<double>(),
                      a["RV"]["filling"].get<double>());
        md << line;
      }
    {
      // Which end of L moves (LFS alone does not say).
      const auto &base = tissue["base_height_mm"];
      const auto &apex = tissue["apex_height_mm"];
      char        line[256];
      std::snprintf(line,
                    sizeof line,
                    "\nFrom the start of the beat to end systole the base "
                    "moves by %+.1f mm and the LV apex by %+.1f mm along the "
                    "long axis (L %.1f -> %.1f mm).\n",
                    base[1].get<double>() - base[0].get<double>(),
                    apex[1].get<double>() - apex[0].get<double>(),
                    tissue["apico_basal_length_mm"][0].get<double>(),
                    tissue["apico_basal_length_mm"][1].get<double>());
      md << line;
    }
    md << "\nTotal activation time: " << activation << ".\n\n"
       << "Peak mean / min / max axial stress over the beat [kPa]:\n\n"
       << "| | peak mean | min | max |\n|---|---|---|---|\n";
    for (const char *s : {"S_ff", "S_ss", "S_nn"})
      {
        const auto &stress = tissue["stress"][s];
        char        line[96];
        std::snprintf(line,
                      sizeof line,
                      "| %s | %.1f | %.1f | %.1f |\n",
                      s,
                      stress["peak_mean_kPa"].get<double>(),
                      stress["min_kPa"].get<double>(),
                      stress["max_kPa"].get<double>());
        md << line;
      }
    md << "\n![PV loops](plots/pv_loop.png)\n\n"
       << "![Pressures](plots/pressures.png) ![Volumes](plots/volumes.png)\n\n";
    if (!end_systole_frame.empty())
      {
        md << "At end systole (frame " << end_systole_frame << "):\n\n";
        for (const char *field :
             {"calcium", "displacement", "S_ff", "fibers", "pv_loop"})
          if (fs::exists(
                folder / "images" /
                (std::string(field) + "_" + end_systole_frame + ".png")))
            md << "![" << field << "](images/" << field << "_"
               << end_systole_frame << ".png) ";
        md << "\n\n";
      }
    md << "Frames: `images/`; fields: `electromechanics.pvd` (ParaView); "
          "traces: `traces.csv`, `wall_traces.csv`.\n";
    solver::io::AtomicFile::write(folder / "report.md", md.str());
  }
} // namespace app
