// The study command: cases, resolutions, the paper's tables.
#include "app/commands/study_command.h"

#include "app/commands/run_command.h"
#include "app/exit_codes.h"

#include "render/backends/figure_renderer.h"
#include "render/backends/png_file.h"
#include "render/core/figure.h"
#include "solver/io/atomic_file.h"

#include <deal.II/base/mpi.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace app
{
  namespace
  {
    namespace fs = std::filesystem;

    struct Case
    {
      std::string name;  ///< "i", "drbm", ...
      std::string label; ///< as in the paper's table
      std::string scene; ///< file name in the scenes folder
      /// The paper's values of this case's table row (NaN: not given).
      std::map<std::string, double> paper;
    };

    const double none = std::nan("");

    std::vector<Case>
    cases_of(const std::string &study)
    {
      if (study == "cross-fibers") // Table 2, and Table 3 for iii, iv, i
        return {{"i",
                 "i) n_f = 0.7, n_s = 0.3, n_n = 0 (f-s)",
                 "cross_fibers_i.prm",
                 {{"EF_LV", 45},
                  {"EF_RV", 44},
                  {"SV_LV", 70.69},
                  {"SV_RV", 71.04},
                  {"LFS", 7},
                  {"WT", 8}}},
                {"ii",
                 "ii) n_f = 1, n_s = 0.3, n_n = 0",
                 "cross_fibers_ii.prm",
                 {{"EF_LV", 54},
                  {"EF_RV", 53},
                  {"SV_LV", 79.40},
                  {"SV_RV", 79.50},
                  {"LFS", none},
                  {"WT", none}}},
                {"iii",
                 "iii) n_f = 1, n_s = 0, n_n = 0 (f)",
                 "cross_fibers_iii.prm",
                 {{"EF_LV", 65},
                  {"EF_RV", 64},
                  {"SV_LV", 89.14},
                  {"SV_RV", 89.08},
                  {"LFS", 17},
                  {"WT", 30}}},
                {"iv",
                 "iv) n_f = 0.7, n_s = 0, n_n = 0.3 (f-n, baseline)",
                 "cross_fibers_iv.prm",
                 {{"EF_LV", 66},
                  {"EF_RV", 65},
                  {"SV_LV", 89.27},
                  {"SV_RV", 89.23},
                  {"LFS", 21},
                  {"WT", 41}}},
                {"v",
                 "v) n_f = 1, n_s = 0, n_n = 0.3",
                 "cross_fibers_v.prm",
                 {{"EF_LV", 69},
                  {"EF_RV", 67},
                  {"SV_LV", 91.14},
                  {"SV_RV", 91.09},
                  {"LFS", none},
                  {"WT", none}}}};
      // Table 4.
      return {{"drbm",
               "D-RBM",
               "fibers_drbm.prm",
               {{"EDV_LV", 137},
                {"EDV_RV", 138},
                {"ESV_LV", 48},
                {"ESV_RV", 49},
                {"EF_LV", 66},
                {"EF_RV", 65},
                {"P_LV", 117},
                {"P_RV", 35},
                {"LFS", 21},
                {"WT", 41}}},
              {"brbm",
               "B-RBM",
               "fibers_brbm.prm",
               {{"EDV_LV", 145},
                {"EDV_RV", 136},
                {"ESV_LV", 58},
                {"ESV_RV", 49},
                {"EF_LV", 60},
                {"EF_RV", 64},
                {"P_LV", 114},
                {"P_RV", 34},
                {"LFS", 25},
                {"WT", 36}}},
              {"rrbm",
               "R-RBM",
               "fibers_rrbm.prm",
               {{"EDV_LV", 138},
                {"EDV_RV", 139},
                {"ESV_LV", 50},
                {"ESV_RV", 50},
                {"EF_LV", 64},
                {"EF_RV", 64},
                {"P_LV", 117},
                {"P_RV", 33},
                {"LFS", 20},
                {"WT", 38}}}};
    }

    /// The coarse resolution: the demo's mesh, steps and monolithic
    /// coupling (scenes/demo.prm), from the circulation's settled 0D state;
    /// two 3D-0D beats, the second reported beside its change from the
    /// first (the limit-cycle procedure would add a third 3D beat, 50 %
    /// more per case); VTU every 50 ms and no frames.
    const std::vector<std::string> coarse_overrides = {
      "geometry/mesh size=10",
      "electrophysiology/time step=0.1",
      "coupling/ep refinements=1",
      "coupling/substeps=50",
      "coupling/circulation coupling=monolithic",
      "coupling/output interval=0.05",
      "coupling/frames=false",
      "coupling/limit cycle/emulator=false",
      "coupling/reference configuration/tolerance=0.1",
      "coupling/saddle point/increment tolerance=1e-6",
      "mechanics/newton/residual tolerance=1e-5",
      "time/number of beats=2"};

    /// The measured row of a case from its biomarkers.json.
    std::map<std::string, double>
    measured(const fs::path &folder)
    {
      std::map<std::string, double> row;
      std::ifstream                 in(folder / "biomarkers.json");
      if (!in)
        return row;
      const auto json = nlohmann::json::parse(in, nullptr, false);
      if (json.is_discarded() || !json.contains("last_beat"))
        return row;
      for (const char *v : {"LV", "RV"})
        {
          const auto       &b = json["last_beat"][v];
          const std::string s = std::string("_") + v;
          row["EDV" + s]      = b["EDV_mL"];
          row["ESV" + s]      = b["ESV_mL"];
          row["SV" + s]       = b["SV_mL"];
          row["EF" + s]       = b["EF_percent"];
          row["P" + s]        = b["peak_pressure_mmHg"];
        }
      // The largest relative change of EDV or ESV from the beat before
      // (issue: a reported beat says how far from periodic it is).
      if (json.contains("beat_to_beat_relative_change"))
        {
          double change = 0;
          for (const char *v : {"LV", "RV"})
            for (const char *w : {"EDV", "ESV"})
              {
                const auto c = json["beat_to_beat_relative_change"]
                                 .value(v, nlohmann::json::object())
                                 .value(w, nlohmann::json());
                if (c.is_number())
                  change = std::max(change, std::abs(c.get<double>()));
              }
          row["beat-to-beat"] = 100 * change;
        }
      if (json.contains("tissue"))
        {
          row["LFS"] = json["tissue"].value("LFS_percent", none);
          row["WT"]  = json["tissue"].value("WT_paper_percent", none);
        }
      return row;
    }

    /// V_k, p_k of the last beat from traces.csv.
    std::array<render::Series, 2>
    last_loops(const fs::path &folder, const double period)
    {
      std::array<render::Series, 2> loops;
      std::ifstream                 in(folder / "traces.csv");
      std::string                   line;
      if (!std::getline(in, line))
        return loops;
      std::vector<std::string> header;
      std::stringstream        names(line);
      for (std::string name; std::getline(names, name, ',');)
        header.push_back(name);
      const auto column = [&](const std::string &name) -> std::size_t {
        return std::find(header.begin(), header.end(), name) - header.begin();
      };
      const std::size_t t    = column("time [s]"),
                        v[2] = {column("V_LV [mL]"), column("V_RV [mL]")},
                        p[2] = {column("p_LV [mmHg]"), column("p_RV [mmHg]")};
      std::vector<std::vector<double>> rows;
      while (std::getline(in, line))
        {
          std::vector<double> values;
          std::stringstream   cells(line);
          for (std::string cell; std::getline(cells, cell, ',');)
            values.push_back(std::atof(cell.c_str()));
          if (values.size() == header.size())
            rows.push_back(values);
        }
      const std::size_t n = header.size();
      if (rows.empty() || t == n || v[0] == n || v[1] == n || p[0] == n ||
          p[1] == n)
        return loops;
      const double end = rows.back()[t];
      for (const auto &row : rows)
        if (row[t] >= end - period - 1e-9)
          for (unsigned k = 0; k < 2; ++k)
            {
              loops[k].x.push_back(row[v[k]]);
              loops[k].y.push_back(row[p[k]]);
            }
      return loops;
    }

    std::string
    cell(const double value, const int digits = 1)
    {
      if (std::isnan(value))
        return "-";
      char text[32];
      std::snprintf(text, sizeof text, "%.*f", digits, value);
      return text;
    }
  } // namespace

  CLI::App *
  add_study_command(CLI::App &app, StudyOptions &options)
  {
    CLI::App *command = app.add_subcommand(
      "study",
      "Run one of the paper's studies: cross-fibers, fiber-methods\n\n"
      "Run one of the paper's studies as coupled 3D-0D runs, one per case: "
      "cross-fibers (Sec. 4.3: scenes/cross_fibers_{i,..,v}.prm, Tables 2-3) "
      "or fiber-methods (Sec. 4.4: scenes/fibers_{drbm,brbm,rrbm}.prm, Table "
      "4); writes each case into its own folder, then study.md (the tables, "
      "the paper's values beside the run's), study.json and plots/ with the "
      "overlaid PV loops. Run it under mpirun to use several ranks.");
    command->add_option("STUDY", options.study, "cross-fibers | fiber-methods")
      ->required()
      ->check(CLI::IsMember({"cross-fibers", "fiber-methods"}));
    command
      ->add_option("--resolution",
                   options.resolution,
                   "coarse: the demo's mesh, steps and coupling, two beats, "
                   "the second reported (about 20 minutes per case on 2 "
                   "ranks); paper: the scenes as they are (baseline.prm: "
                   "hours per case)")
      ->check(CLI::IsMember({"coarse", "paper"}));
    command->add_option("--scenes",
                        options.scenes,
                        "folder of the study's scenes (default scenes)");
    command->add_option(
      "--out",
      options.output_directory,
      "output folder (default out/study-<STUDY>-<resolution>)");
    command->add_option("--set",
                        options.overrides,
                        "override an entry of every case: section/entry=value "
                        "(repeatable, after the resolution's)");
    command
      ->add_option("--cases",
                   options.only_cases,
                   "run only these cases (cross-fibers: i ii iii iv v; "
                   "fiber-methods: drbm brbm rrbm); the tables show every "
                   "case whose folder exists in --out, so a study can be run "
                   "in parts")
      ->delimiter(',');
    command->add_flag("--tables-only",
                      options.tables_only,
                      "run nothing: write study.md, study.json and the plots "
                      "from the case folders already in --out");
    return command;
  }

  int
  study(const StudyOptions &options)
  {
    const bool is_root =
      dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    const fs::path          out   = options.output_directory.empty()
                                      ? fs::path("out") / ("study-" + options.study + "-" +
                                                options.resolution)
                                      : fs::path(options.output_directory);
    const std::vector<Case> cases = cases_of(options.study);
    for (const auto &c : cases)
      if (!fs::exists(fs::path(options.scenes) / c.scene))
        {
          if (is_root)
            std::cerr << "heartloop: error: --scenes " << options.scenes
                      << ": no " << c.scene << " (the study's scenes)\n";
          return bad_input;
        }

    for (const auto &name : options.only_cases)
      if (std::none_of(cases.begin(), cases.end(), [&](const Case &c) {
            return c.name == name;
          }))
        {
          if (is_root)
            std::cerr << "heartloop: error: --cases: no case '" << name
                      << "' in the " << options.study << " study\n";
          return bad_input;
        }

    // 1. The runs, one after the other.
    int status = success;
    for (std::size_t k = 0; k < cases.size() && !options.tables_only; ++k)
      {
        if (!options.only_cases.empty() &&
            std::find(options.only_cases.begin(),
                      options.only_cases.end(),
                      cases[k].name) == options.only_cases.end())
          continue;
        RunOptions run_options;
        run_options.scene_file =
          (fs::path(options.scenes) / cases[k].scene).string();
        run_options.output_directory = (out / cases[k].name).string();
        if (options.resolution == "coarse")
          run_options.overrides = coarse_overrides;
        run_options.overrides.insert(run_options.overrides.end(),
                                     options.overrides.begin(),
                                     options.overrides.end());
        if (is_root)
          std::cerr << "heartloop: study " << options.study << ": case "
                    << k + 1 << "/" << cases.size() << " " << cases[k].label
                    << "\n";
        const int code = run(run_options);
        if (code == bad_input)
          return bad_input;
        if (code != success)
          status = run_failure;
      }
    if (!is_root)
      return status;

    // 2. The tables: the run beside the paper, per case.
    std::vector<std::string> columns =
      options.study == "cross-fibers"
        ? std::vector<std::string>{"EF_LV",
                                   "EF_RV",
                                   "SV_LV",
                                   "SV_RV",
                                   "LFS",
                                   "WT",
                                   "beat-to-beat"}
        : std::vector<std::string>{"EDV_LV",
                                   "EDV_RV",
                                   "ESV_LV",
                                   "ESV_RV",
                                   "EF_LV",
                                   "EF_RV",
                                   "P_LV",
                                   "P_RV",
                                   "LFS",
                                   "WT",
                                   "beat-to-beat"};
    const std::map<std::string, std::string> units = {{"EF_LV", "%"},
                                                      {"EF_RV", "%"},
                                                      {"SV_LV", "mL"},
                                                      {"SV_RV", "mL"},
                                                      {"LFS", "%"},
                                                      {"WT", "%"},
                                                      {"EDV_LV", "mL"},
                                                      {"EDV_RV", "mL"},
                                                      {"ESV_LV", "mL"},
                                                      {"ESV_RV", "mL"},
                                                      {"P_LV", "mmHg"},
                                                      {"P_RV", "mmHg"},
                                                      {"beat-to-beat", "%"}};
    std::ostringstream                       md;
    nlohmann::ordered_json                   json;
    json["study"]      = options.study;
    json["resolution"] = options.resolution;
    md << "# heartloop study " << options.study << " (" << options.resolution
       << " resolution)\n\n"
       << "Each cell: this run / the paper ("
       << (options.study == "cross-fibers" ? "Tables 2 and 3" : "Table 4")
       << "; the paper's Zygote heart at h = 3 mm, three beats after the "
          "limit-cycle procedure). Not tuned to the paper's values. "
          "beat-to-beat: the largest relative change of EDV or ESV (LV, RV) "
          "from the beat before the reported one.";
    if (options.resolution == "coarse")
      {
        md << " Coarse: every case with the overrides";
        for (const auto &o : coarse_overrides)
          md << " `" << o << "`";
        md << ".";
      }
    md << "\n\n| case |";
    for (const auto &c : columns)
      md << ' ' << c << " [" << units.at(c) << "] |";
    md << "\n|---|";
    for (std::size_t i = 0; i < columns.size(); ++i)
      md << "---|";
    md << '\n';
    const render::Color           colors[] = {render::palette::orange,
                                              render::palette::sky_blue,
                                              render::palette::green,
                                              render::palette::vermillion,
                                              render::palette::purple};
    std::array<render::Figure, 2> figures;
    for (unsigned v = 0; v < 2; ++v)
      {
        figures[v].title = std::string(v == 0 ? "LV" : "RV") +
                           " pressure-volume loops, last beat";
        figures[v].x_axis.label = "Volume [mL]";
        figures[v].y_axis.label = "Pressure [mmHg]";
      }
    for (std::size_t k = 0; k < cases.size(); ++k)
      {
        const auto row = measured(out / cases[k].name);
        md << "| " << cases[k].label << " |";
        auto &entry    = json["cases"][cases[k].name];
        entry["label"] = cases[k].label;
        for (const auto &c : columns)
          {
            const double value = row.count(c) ? row.at(c) : std::nan("");
            const double paper =
              cases[k].paper.count(c) ? cases[k].paper.at(c) : none;
            md << ' ' << cell(value) << " / "
               << cell(paper, paper == std::round(paper) ? 0 : 2) << " |";
            entry["measured"][c] =
              std::isnan(value) ? nlohmann::json() : nlohmann::json(value);
            entry["paper"][c] =
              std::isnan(paper) ? nlohmann::json() : nlohmann::json(paper);
          }
        md << '\n';
        std::ifstream biomarkers(out / cases[k].name / "biomarkers.json");
        const auto   parsed = nlohmann::json::parse(biomarkers, nullptr, false);
        const double period =
          parsed.is_object() ? parsed.value("heartbeat_period_s", 0.8) : 0.8;
        auto loops = last_loops(out / cases[k].name, period);
        for (unsigned v = 0; v < 2; ++v)
          {
            loops[v].label      = cases[k].label;
            loops[v].color      = colors[k % 5];
            loops[v].line_width = 3.0f;
            figures[v].series.push_back(loops[v]);
          }
      }
    md << "\n![LV](plots/pv_loops_lv.png) ![RV](plots/pv_loops_rv.png)\n";
    fs::create_directories(out / "plots");
    solver::io::AtomicFile::write(out / "study.md", md.str());
    solver::io::AtomicFile::write(out / "study.json", json.dump(2) + "\n");
    render::FigureRenderer renderer(20);
    render::write_png(out / "plots" / "pv_loops_lv.png",
                      renderer.render(figures[0]));
    render::write_png(out / "plots" / "pv_loops_rv.png",
                      renderer.render(figures[1]));
    std::cout << fs::absolute(out).lexically_normal().string() << '\n';
    return status;
  }
} // namespace app
