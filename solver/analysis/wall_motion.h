// Shape and stress biomarkers of the deformed biventricle (paper Sec. 4.2,
// Table 1: LFS and WT; Sec. 4.3: the mean, min and max of S_ff, S_ss, S_nn).
#pragma once

#include "solver/mechanics/mechanics_solver.h"

#include <array>
#include <vector>

namespace solver::analysis
{
  /// One sample of the deformed wall.
  struct WallSample
  {
    /// Apico-basal distance L: the mean height of the base minus the height
    /// of the LV endocardial apex (paper Sec. 4.2) [mm].
    double apico_basal_length;
    /// Its two ends: the height (z) of the deformed base (area-weighted
    /// mean) and of the LV endocardial apex [mm]. Which end moves is what
    /// LFS does not say (the paper, Sec. 4.2: the base descends, the apex
    /// stays).
    double base_height, apex_height;
    /// LV wall thickness T on the mid-ventricular slice: mean distance of
    /// the epicardium from the LV axis minus that of the endocardium, on the
    /// lateral (free) wall [mm].
    double wall_thickness;
    /// Volume-weighted mean, min and max over the cells of S_ff, S_ss, S_nn
    /// (cell averages, paper Sec. 4.3) [kPa].
    std::array<std::array<double, 3>, 3> stress; // [f|s|n][mean|min|max]
  };

  /**
   * Measures WallSample on the mechanics mesh of the idealized (or any
   * base-at-the-top) biventricle: the long axis is z, the base is the
   * boundary with id geometry::boundary_id::base. Chosen in the reference
   * configuration, once: the LV endocardial apex (the vertex of lowest z),
   * and the mid-ventricular slice, the faces of the LV endocardium and the
   * epicardium whose centres lie within half a slab width of the height
   * halfway between that apex and the base, on the side of the LV away from
   * the RV (x below the LV axis). Collective.
   */
  class WallMotion
  {
  public:
    explicit WallMotion(const mechanics::MechanicsSolver &mechanics);

    /// The wall at the mechanics solver's current displacement.
    WallSample
    measure() const;

  private:
    const mechanics::MechanicsSolver &mechanics_;
    bool                              owns_apex_ = false;
    unsigned                          apex_cell_ = 0, apex_vertex_ = 0;
    double                            slice_height_ = 0, slab_ = 0;
    double                            lv_axis_x_ = 0;
  };

  /// LFS = (L_0 - L) / L_0 and the wall thickening in both definitions
  /// [%], from the samples at the start of the beat (index @p start) and at
  /// end systole (@p end). The paper (Sec. 4.2) prints WT = (T - T_0) / T,
  /// dividing by the end-systolic T, while the literature range it quotes
  /// (18-100 %, Sechtem et al. 1987) is for the clinical (T - T_0) / T_0.
  struct ShorteningAndThickening
  {
    double lfs_percent;
    double wt_paper_percent;    ///< (T - T_0) / T, as the paper prints it
    double wt_clinical_percent; ///< (T - T_0) / T_0
  };
  ShorteningAndThickening
  shortening_and_thickening(const std::vector<WallSample> &samples,
                            std::size_t                    start,
                            std::size_t                    end);
} // namespace solver::analysis
