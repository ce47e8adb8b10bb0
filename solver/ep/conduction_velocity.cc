// The strand's conduction velocity and the calibration of the
// conductivities.
#include "solver/ep/conduction_velocity.h"

#include "solver/core/input_error.h"
#include "solver/core/units.h"
#include "solver/ep/monodomain_solver.h"
#include "solver/io/atomic_file.h"
#include "solver/io/cache_key.h"

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>

namespace solver::ep
{
  namespace
  {
    using core::metre_per_millimetre;

    /// The mean activation time [ms] of the nodes at x = @p x [m] (NaN if
    /// one is not activated). Collective.
    double
    activation_time_at(const MonodomainSolver &solver, const double x)
    {
      const auto &times = solver.activation_time(); // -1: not yet
      const auto &owned = solver.dof_handler().locally_owned_dofs();
      std::set<dealii::types::global_dof_index> seen;
      double                                    sum = 0, count = 0, missing = 0;
      for (const auto &cell : solver.dof_handler().active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned v : cell->vertex_indices())
            {
              const auto dof = cell->vertex_dof_index(v, 0);
              if (!owned.is_element(dof) ||
                  std::abs(cell->vertex(v)[0] - x) > 1e-9 ||
                  !seen.insert(dof).second)
                continue;
              const double t = times[dof];
              if (t < 0)
                missing += 1;
              else
                sum += t;
              count += 1;
            }
      const MPI_Comm comm = solver.dof_handler().get_communicator();
      sum                 = dealii::Utilities::MPI::sum(sum, comm);
      count               = dealii::Utilities::MPI::sum(count, comm);
      missing             = dealii::Utilities::MPI::sum(missing, comm);
      return count > 0 && missing == 0
               ? sum / count
               : std::numeric_limits<double>::quiet_NaN();
    }

    // Bump when the strand, the iteration or the monodomain discretization
    // change: older caches then no longer match.
    constexpr const char *calibration_version = "strand-q1-bdf2/2";

    /// Every input of a calibration, as text.
    std::string
    canonical_inputs(const MonodomainParameters &p, const double element_size)
    {
      const ConductionVelocityParameters &cv   = p.conduction_velocity;
      std::string                         text = calibration_version;
      text += ";h=" + io::round_trip(element_size);
      text += ";tau=" + io::round_trip(p.time_step);
      text += ";chi=" + io::round_trip(p.surface_to_volume);
      text += ";Cm=" + io::round_trip(p.membrane_capacitance);
      text += ";threshold=" + io::round_trip(p.activation_threshold);
      text += ";tolerance=" + io::round_trip(p.solver_tolerance);
      text +=
        std::string(";ionic=") +
        (p.ionic_model == MonodomainParameters::IonicModel::ttp06 ? "ttp06"
                                                                  : "none");
      for (const Conductivities &s : {p.myocardium, p.fast_layer})
        text += ";sigma=" + io::round_trip(s.longitudinal) + "," +
                io::round_trip(s.transversal) + "," + io::round_trip(s.normal);
      text += std::string(";targets=") +
              (cv.targets == ConductionVelocityParameters::Targets::converged
                 ? "converged"
                 : "given");
      if (cv.targets == ConductionVelocityParameters::Targets::converged)
        text += ",h=" + io::round_trip(converged_element_size) +
                ",tau=" + io::round_trip(converged_time_step);
      else
        for (const Velocities *v :
             {&cv.myocardium_velocities, &cv.fast_layer_velocities})
          for (const double value : *v)
            text += "," + io::round_trip(value);
      return text;
    }

    std::array<double, 3>
    as_array(const Conductivities &s)
    {
      return {{s.longitudinal, s.transversal, s.normal}};
    }

    Conductivities
    as_conductivities(const std::array<double, 3> &s)
    {
      return {s[0], s[1], s[2]};
    }

    nlohmann::json
    to_json(const ConductivityCalibration &c)
    {
      return {{"element_size_mm", c.element_size},
              {"myocardium_targets_m_per_s", c.myocardium_targets},
              {"fast_layer_targets_m_per_s", c.fast_layer_targets},
              {"myocardium_sigma_mS_per_cm", as_array(c.myocardium)},
              {"fast_layer_sigma_mS_per_cm", as_array(c.fast_layer)},
              {"myocardium_velocities_m_per_s", c.myocardium_velocities},
              {"fast_layer_velocities_m_per_s", c.fast_layer_velocities},
              {"strand_runs", c.strand_runs},
              {"wall_s", c.wall_time}};
    }

    ConductivityCalibration
    from_json(const nlohmann::json &j)
    {
      ConductivityCalibration c;
      c.element_size = j.at("element_size_mm").get<double>();
      c.myocardium_targets =
        j.at("myocardium_targets_m_per_s").get<Velocities>();
      c.fast_layer_targets =
        j.at("fast_layer_targets_m_per_s").get<Velocities>();
      c.myocardium = as_conductivities(
        j.at("myocardium_sigma_mS_per_cm").get<std::array<double, 3>>());
      c.fast_layer = as_conductivities(
        j.at("fast_layer_sigma_mS_per_cm").get<std::array<double, 3>>());
      c.myocardium_velocities =
        j.at("myocardium_velocities_m_per_s").get<Velocities>();
      c.fast_layer_velocities =
        j.at("fast_layer_velocities_m_per_s").get<Velocities>();
      c.strand_runs = j.at("strand_runs").get<unsigned>();
      return c;
    }
    /// The text of @p file, read on rank 0 and broadcast ("" if none).
    std::string
    read_cache(const std::filesystem::path &file, const MPI_Comm comm)
    {
      std::string text;
      if (dealii::Utilities::MPI::this_mpi_process(comm) == 0 &&
          std::filesystem::exists(file))
        {
          std::ifstream in(file);
          text.assign(std::istreambuf_iterator<char>(in), {});
        }
      return dealii::Utilities::MPI::broadcast(comm, text, 0);
    }

    /// Writes @p text to @p file on rank 0; an unwritable cache costs the
    /// next run the computation, nothing else.
    void
    write_cache(const std::filesystem::path &file,
                const std::string           &text,
                const MPI_Comm               comm)
    {
      if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
        return;
      std::error_code error;
      std::filesystem::create_directories(file.parent_path(), error);
      if (!error)
        try
          {
            io::AtomicFile::write(file, text);
          }
        catch (const std::exception &)
          {
          }
    }
  } // namespace

  double
  strand_conduction_velocity(const MonodomainParameters &parameters,
                             const double                element_size,
                             const double                sigma,
                             const MPI_Comm              comm,
                             const unsigned              elements_across)
  {
    const double   h = element_size * metre_per_millimetre; // [m]
    const unsigned n_cells =
      std::max(16u, static_cast<unsigned>(std::ceil(16e-3 / h - 1e-9)));
    const double length = n_cells * h;
    const double width  = elements_across * h;
    // A row of cubes, one element (or elements_across) across.
    dealii::parallel::distributed::Triangulation<3> strand(comm);
    dealii::GridGenerator::subdivided_hyper_rectangle(
      strand,
      {n_cells, elements_across, elements_across},
      dealii::Point<3>(0, 0, 0),
      dealii::Point<3>(length, width, width));

    dealii::Tensor<1, 3> e_x, e_y, e_z;
    e_x[0] = e_y[1] = e_z[2] = 1;
    const fibers::FiberField fibers =
      make_uniform_fiber_field(strand, e_x, e_y, e_z);

    MonodomainParameters strand_parameters = parameters;
    strand_parameters.myocardium           = {sigma, sigma, sigma};
    strand_parameters.fast_layer           = strand_parameters.myocardium;
    strand_parameters.protocol      = MonodomainParameters::Protocol::spheres;
    strand_parameters.pacing_period = 0;
    Stimulus pacing;
    pacing.shape          = Stimulus::Shape::box;
    pacing.lower_corner   = dealii::Point<3>(-1, -1, -1);
    const double width_mm = core::millimetre_per_metre * width;
    pacing.upper_corner =
      dealii::Point<3>(std::max(1.5, element_size), width_mm + 1, width_mm + 1);
    pacing.centre             = dealii::Point<3>(0, 0, 0);
    pacing.radius             = 1;
    pacing.amplitude          = 50000; // [uA/cm^3], as the paper's stimuli
    pacing.onset              = 0;
    pacing.duration           = 2;
    pacing.entry              = "electrophysiology/conduction velocity";
    strand_parameters.stimuli = {pacing};
    MonodomainSolver solver(strand_parameters, fibers);

    // Until the far probe is activated; a front slower than 0.05 m/s (a
    // tenth of the myocardium's) counts as blocked.
    const double x_near   = (n_cells / 4) * h;
    const double x_far    = (3 * n_cells / 4) * h;
    const double end_time = core::millisecond_per_second * length / 0.05;
    while (solver.time() < end_time)
      {
        for (unsigned k = 0; k < 50; ++k)
          solver.step();
        if (!std::isnan(activation_time_at(solver, x_far)))
          break;
      }
    const double t_near = activation_time_at(solver, x_near);
    const double t_far  = activation_time_at(solver, x_far);
    if (std::isnan(t_near) || std::isnan(t_far) || !(t_far > t_near))
      return 0;
    return (x_far - x_near) / (core::second_per_millisecond * (t_far - t_near));
  }

  double
  mean_edge_length(
    const dealii::parallel::distributed::Triangulation<3> &triangulation)
  {
    double sum = 0, count = 0;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned l : cell->line_indices())
          {
            sum += cell->line(l)->diameter();
            count += 1;
          }
    const MPI_Comm comm = triangulation.get_communicator();
    return core::millimetre_per_metre * dealii::Utilities::MPI::sum(sum, comm) /
           dealii::Utilities::MPI::sum(count, comm);
  }

  ConductivityCalibration
  calibrate_conductivities(const MonodomainParameters  &parameters,
                           const double                 element_size,
                           const std::filesystem::path &cache_folder,
                           const MPI_Comm               comm)
  {
    const auto start                       = std::chrono::steady_clock::now();
    const ConductionVelocityParameters &cv = parameters.conduction_velocity;

    ConductivityCalibration result;
    result.element_size = element_size;
    result.cache_file =
      cache_folder /
      ("conductivities_" +
       io::cache_key(canonical_inputs(parameters, element_size)) + ".json");

    // Rank 0 reads the cache; every rank learns whether it did.
    const std::string cached = read_cache(result.cache_file, comm);
    if (!cached.empty())
      try
        {
          ConductivityCalibration c = from_json(nlohmann::json::parse(cached));
          c.cache_file              = result.cache_file;
          c.loaded_from_cache       = true;
          return c;
        }
      catch (const std::exception &)
        {
          // A damaged cache is computed again (and replaced).
        }

    const auto velocity =
      [&](const MonodomainParameters &p, const double h, const double sigma) {
        ++result.strand_runs;
        return strand_conduction_velocity(p, h, sigma, comm);
      };

    // The targets: given, or the scene's sigma on the converged strand.
    const std::array<const Conductivities *, 2> scene{
      {&parameters.myocardium, &parameters.fast_layer}};
    const std::array<Velocities *, 2> targets{
      {&result.myocardium_targets, &result.fast_layer_targets}};
    const std::array<const char *, 2> entries{
      {"electrophysiology/conduction velocity/myocardium velocities",
       "electrophysiology/conduction velocity/fast layer velocities"}};
    if (cv.targets == ConductionVelocityParameters::Targets::given)
      {
        result.myocardium_targets = cv.myocardium_velocities;
        result.fast_layer_targets = cv.fast_layer_velocities;
      }
    else
      {
        // The same for every element size: cached on their own.
        MonodomainParameters converged = parameters;
        converged.time_step            = converged_time_step;
        const std::filesystem::path targets_file =
          cache_folder /
          ("converged_velocities_" +
           io::cache_key(canonical_inputs(converged, converged_element_size)) +
           ".json");
        bool              known = false;
        const std::string text  = read_cache(targets_file, comm);
        if (!text.empty())
          try
            {
              const nlohmann::json j    = nlohmann::json::parse(text);
              result.myocardium_targets = j.at("myocardium").get<Velocities>();
              result.fast_layer_targets = j.at("fast_layer").get<Velocities>();
              known                     = true;
            }
          catch (const std::exception &)
            {
              // A damaged cache is computed again (and replaced).
            }
        if (!known)
          {
            for (unsigned region = 0; region < 2; ++region)
              for (unsigned k = 0; k < 3; ++k)
                (*targets[region])[k] = velocity(converged,
                                                 converged_element_size,
                                                 as_array(*scene[region])[k]);
            write_cache(
              targets_file,
              nlohmann::json{{"myocardium", result.myocardium_targets},
                             {"fast_layer", result.fast_layer_targets}}
                  .dump(2) +
                "\n",
              comm);
          }
      }

    // sigma <- sigma (v*/v)^2, from the scene's sigma.
    std::array<std::array<double, 3>, 2> sigma, achieved;
    for (unsigned region = 0; region < 2; ++region)
      for (unsigned k = 0; k < 3; ++k)
        {
          const double target = (*targets[region])[k];
          if (!(target > 0))
            throw core::InputError(entries[region],
                                   "the target velocities must be positive");
          const double initial = as_array(*scene[region])[k];
          double       s       = initial;
          double       v       = velocity(parameters, element_size, s);
          // A blocked front: 4 times sigma until it conducts.
          const double cap = 100 * initial;
          while (!(v > 0) && s < cap)
            v = velocity(parameters, element_size, s = std::min(4 * s, cap));
          // Secant steps on log v(log sigma), started with the continuum's
          // v ~ sqrt(sigma) and kept inside the bracket found so far (near
          // block v grows faster than sqrt(sigma), and the plain update
          // sigma (v*/v)^2 oscillates).
          double lower = 0, upper = 0, s_previous = 0, v_previous = 0;
          for (unsigned iteration = 0;
               iteration < 30 && std::abs(v - target) > 5e-3 * target;
               ++iteration)
            {
              // A blocked front (v = 0) is below the target too.
              (v < target ? lower : upper) = s;
              double next                  = 4 * s;
              if (v > 0)
                {
                  double exponent = 0.5;
                  if (v_previous > 0 && s_previous != s)
                    exponent = std::clamp(std::log(v / v_previous) /
                                            std::log(s / s_previous),
                                          0.2,
                                          2.0);
                  next = s * std::pow(target / v, 1 / exponent);
                }
              if (lower > 0 && upper > 0 && !(next > lower && next < upper))
                next = std::sqrt(lower * upper);
              // At most 100 times the scene's sigma: beyond, unreachable.
              if (s >= cap && v < target)
                break;
              next       = std::min(next, cap);
              s_previous = s;
              v_previous = v;
              s          = next;
              v          = velocity(parameters, element_size, s);
            }
          if (!(std::abs(v - target) <= 0.05 * target))
            {
              char message[256];
              std::snprintf(message,
                            sizeof message,
                            "%.3g m/s cannot be reached at an EP element "
                            "size of %.3g mm (reached %.3g m/s with sigma = "
                            "%.3g mS/cm); refine the EP mesh",
                            target,
                            element_size,
                            v,
                            s);
              throw core::InputError(entries[region], message);
            }
          sigma[region][k]    = s;
          achieved[region][k] = v;
        }
    result.myocardium            = as_conductivities(sigma[0]);
    result.fast_layer            = as_conductivities(sigma[1]);
    result.myocardium_velocities = achieved[0];
    result.fast_layer_velocities = achieved[1];
    result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();
    write_cache(result.cache_file, to_json(result).dump(2) + "\n", comm);
    return result;
  }
} // namespace solver::ep
