// Movies of a run's frames through ffmpeg.
#include "app/commands/movie_command.h"
#include "app/commands/option_checks.h"

#include "app/exit_codes.h"
#include "app/scene/scene_loading.h"
#include "render/backends/png_file.h"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <map>
#include <regex>
#include <stdexcept>
#include <unistd.h>
#include <vector>

extern char **environ;

namespace app
{
  namespace
  {
    namespace fs = std::filesystem;

    /// The paper's baseline figure, left to right.
    const std::vector<std::string> baseline_panels{"calcium",
                                                   "displacement",
                                                   "pv_loop"};

    /// images/<series>_NNNN.png of @p folder by frame number.
    std::map<unsigned, fs::path>
    frames_of(const fs::path &folder, const std::string &series)
    {
      std::map<unsigned, fs::path> frames;
      const std::regex             name(series + "_([0-9]{4})\\.png");
      std::error_code              ignored;
      for (const auto &entry : fs::directory_iterator(folder, ignored))
        {
          std::smatch       match;
          const std::string file = entry.path().filename().string();
          if (std::regex_match(file, match, name))
            frames[std::stoul(match[1])] = entry.path();
        }
      return frames;
    }

    /// The series in @p folder ("calcium", "S_ff", ...).
    std::vector<std::string>
    series_in(const fs::path &folder)
    {
      std::vector<std::string> names;
      const std::regex         name("(.+)_[0-9]{4}\\.png");
      std::error_code          ignored;
      for (const auto &entry : fs::directory_iterator(folder, ignored))
        {
          std::smatch       match;
          const std::string file = entry.path().filename().string();
          if (std::regex_match(file, match, name) &&
              std::find(names.begin(), names.end(), match[1]) == names.end())
            names.push_back(match[1]);
        }
      std::sort(names.begin(), names.end());
      return names;
    }

    /// Panels side by side, top-aligned on white.
    render::Image
    side_by_side(const std::vector<render::Image> &panels)
    {
      unsigned width = 0, height = 0;
      for (const auto &p : panels)
        width += p.width, height = std::max(height, p.height);
      render::Image composed(width, height);
      unsigned      left = 0;
      for (const auto &p : panels)
        {
          for (unsigned y = 0; y < p.height; ++y)
            std::copy(p.pixel(0, y),
                      p.pixel(0, y) + 4 * p.width,
                      composed.pixel(left, y));
          left += p.width;
        }
      return composed;
    }

    /// Runs @p argv (argv[0] looked up in PATH) with stdout and stderr into
    /// @p log; the exit code, -1 if the program is not on PATH. Throws if
    /// the log cannot be written or the program cannot be started otherwise.
    int
    run_program(const std::vector<std::string> &argv, const fs::path &log)
    {
      std::vector<char *> args;
      for (const auto &a : argv)
        args.push_back(const_cast<char *>(a.c_str()));
      args.push_back(nullptr);
      const int log_fd =
        ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (log_fd < 0)
        throw std::runtime_error(log.string() + ": cannot write (" +
                                 std::strerror(errno) + ")");
      posix_spawn_file_actions_t actions;
      posix_spawn_file_actions_init(&actions);
      posix_spawn_file_actions_adddup2(&actions, log_fd, 1);
      posix_spawn_file_actions_adddup2(&actions, log_fd, 2);
      pid_t     pid = 0;
      const int failed =
        posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
      posix_spawn_file_actions_destroy(&actions);
      ::close(log_fd);
      if (failed == ENOENT)
        return -1;
      if (failed != 0)
        throw std::runtime_error(std::string("cannot start ") + args[0] + " (" +
                                 std::strerror(failed) + ")");
      int status = 0;
      if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status))
        throw std::runtime_error(std::string(args[0]) + " did not exit");
      return WEXITSTATUS(status);
    }
  } // namespace

  CLI::App *
  add_movie_command(CLI::App &app, MovieOptions &options)
  {
    CLI::App *command = app.add_subcommand(
      "movie",
      "Assemble a coupled run's frames into an MP4 movie\n\n"
      "Assemble a coupled run's frames into an MP4 with ffmpeg: one series "
      "of RUN_DIR/images (--field calcium, displacement, S_ff, S_ss, S_nn, "
      "fibers, potential, pv_loop) or the paper's baseline figure as a "
      "multi-panel movie (--layout baseline: calcium | displacement | PV "
      "loop with the time marker). Writes RUN_DIR/movies/NAME.mp4, whose "
      "path is printed last.");
    command
      ->add_option("RUN_DIR", options.run_directory, "a run's output folder")
      ->required();
    auto *field = command->add_option("--field",
                                      options.field,
                                      "the frame series (images/F_NNNN.png)");
    command
      ->add_option("--layout",
                   options.layout,
                   "baseline: the multi-panel movie")
      ->check(CLI::IsMember({"baseline"}))
      ->excludes(field);
    command->add_option("--fps", options.fps, "frames per second (default 10)")
      ->check(finite_number)
      ->check(CLI::Range(0.1, 120.0));
    command->add_option(
      "--out",
      options.output,
      "the MP4 (default RUN_DIR/movies/<field or layout>.mp4)");
    command->add_flag("--frames-only",
                      options.frames_only,
                      "compose the panels (--layout) but do not call ffmpeg");
    command
      ->add_option("--images",
                   options.images,
                   "the frames' folder in RUN_DIR (default images; rendered "
                   "for the frames of heartloop render RUN_DIR)")
      ->check(CLI::IsMember({"images", "rendered"}));
    return command;
  }

  int
  make_movie(const MovieOptions &options)
  {
    const auto refuse = [](const std::string &why) {
      std::cerr << "heartloop: error: " << why << '\n';
      return bad_input;
    };
    const fs::path run(options.run_directory);
    const fs::path images = run / options.images;
    if (!fs::is_directory(images))
      return refuse(run.string() + ": no " + options.images +
                    "/ folder (a coupled run with coupling/frames = true "
                    "writes images/, heartloop render RUN_DIR rendered/)");
    if (options.field.empty() && options.layout.empty())
      return refuse("movie: give --field F or --layout baseline");
    if (!std::regex_match(options.field, std::regex("[A-Za-z0-9_|]*")))
      return refuse("--field " + options.field +
                    ": a frame series is letters, digits and _");
    const std::string name =
      options.layout.empty() ? options.field : options.layout;
    if (!options.output.empty())
      {
        const std::string refusal =
          output_refusal("--out", options.output, false);
        if (!refusal.empty())
          return refuse(refusal + (fs::is_directory(options.output)
                                     ? " (name the movie file, NAME.mp4)"
                                     : ""));
      }

    // 1. The frames, numbered without gaps from the first.
    const std::vector<std::string> series =
      options.layout.empty() ? std::vector<std::string>{options.field}
                             : baseline_panels;
    std::vector<std::map<unsigned, fs::path>> frames;
    for (const auto &s : series)
      {
        frames.push_back(frames_of(images, s));
        if (frames.back().empty())
          {
            std::string available;
            for (const auto &n : series_in(images))
              available += (available.empty() ? "" : ", ") + n;
            return refuse("--field " + s + ": no " + s + "_NNNN.png in " +
                          images.string() + " (there: " + available + ")");
          }
        const unsigned first = frames.back().begin()->first;
        const unsigned last  = frames.back().rbegin()->first;
        if (last - first + 1 != frames.back().size() ||
            (frames.size() > 1 && frames.back().size() != frames[0].size()))
          return refuse(images.string() + ": the " + s +
                        " frames are not numbered without gaps like the "
                        "others (a run interrupted while writing them?)");
      }

    // 2. Every frame readable and of one size: ffmpeg would drop a
    //    truncated one and write a shorter movie without a word.
    for (const auto &s : frames)
      {
        unsigned width = 0, height = 0;
        for (const auto &[number, file] : s)
          try
            {
              const render::Image image = render::read_png(file);
              if (width == 0)
                std::tie(width, height) = std::pair(image.width, image.height);
              else if (image.width != width || image.height != height)
                return refuse(
                  file.string() + ": " + std::to_string(image.width) + " x " +
                  std::to_string(image.height) +
                  " px, the series' first frame " + std::to_string(width) +
                  " x " + std::to_string(height));
            }
          catch (const render::PngError &error)
            {
              return refuse(error.what());
            }
      }

    // 3. Panels of the layout.
    fs::create_directories(run / "movies");
    fs::path pattern = images / (series[0] + "_%04d.png");
    unsigned start   = frames[0].begin()->first;
    if (!options.layout.empty())
      {
        const fs::path folder = run / "movies" / (name + "_frames");
        fs::create_directories(folder);
        try
          {
            for (const auto &[number, first_file] : frames[0])
              {
                std::vector<render::Image> panels;
                for (const auto &s : frames)
                  panels.push_back(render::read_png(s.at(number)));
                char file[32];
                std::snprintf(file, sizeof file, "panel_%04u.png", number);
                render::write_png(folder / file, side_by_side(panels));
              }
          }
        catch (const render::PngError &error)
          {
            return refuse(error.what());
          }
        pattern = folder / "panel_%04d.png";
        if (options.frames_only)
          {
            std::cout << fs::absolute(folder).lexically_normal().string()
                      << '\n';
            return success;
          }
      }

    // 4. ffmpeg, into a temporary name renamed when complete.
    const fs::path movie   = options.output.empty()
                               ? run / "movies" / (name + ".mp4")
                               : fs::path(options.output);
    const fs::path partial = movie.string() + ".partial.mp4";
    const fs::path log     = movie.string() + ".ffmpeg.log";
    char           rate[32];
    std::snprintf(rate, sizeof rate, "%g", options.fps);
    int code = 0;
    try
      {
        code = run_program({"ffmpeg",
                            "-y",
                            "-loglevel",
                            "error",
                            "-framerate",
                            rate,
                            "-start_number",
                            std::to_string(start),
                            "-i",
                            pattern.string(),
                            "-vf",
                            "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white",
                            "-c:v",
                            "libx264",
                            "-pix_fmt",
                            "yuv420p",
                            "-movflags",
                            "+faststart",
                            partial.string()},
                           log);
      }
    catch (const std::exception &error)
      {
        std::cerr << "heartloop: error: " << error.what() << '\n';
        return run_failure;
      }
    if (code == -1)
      {
        std::cerr << "heartloop: error: ffmpeg not found on PATH: install it "
                     "(apt-get install ffmpeg; scripts/setup.sh does), or "
                     "use --frames-only for the composed frames\n";
        fs::remove(log);
        return run_failure;
      }
    if (code != 0)
      {
        std::error_code ignored;
        fs::remove(partial, ignored);
        std::cerr << "heartloop: error: ffmpeg failed (exit " << code
                  << "); its messages are in " << log.string() << '\n';
        return run_failure;
      }
    fs::rename(partial, movie);
    fs::remove(log);
    std::cout << fs::absolute(movie).lexically_normal().string() << '\n';
    return success;
  }
} // namespace app
