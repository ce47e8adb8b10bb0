// Colormaps for 3D figures: a viridis-like sequential map for magnitudes, a
// blue-white-red diverging map for signed fields and a categorical palette
// for tags. Plain colour arithmetic, no GL.
#pragma once

#include "render/core/figure.h"

#include <cstddef>

namespace render
{
  enum class ColormapKind
  {
    sequential, ///< dark violet to yellow, lightness rising monotonically
    diverging,  ///< blue, white at the centre, red; equal lightness at ends
    categorical ///< the Okabe-Ito colours, for tags
  };

  /**
   * A colormap sampled at t in [0, 1] (clamped). The continuous maps are
   * piecewise linear between anchor colours in linear light, so the
   * luminance Y, and hence CIE L*, is monotone on every piece; the anchors
   * are chosen so that L* rises over the whole sequential map and rises then
   * falls, symmetrically, over the diverging map. Colours are sRGB
   * components in [0, 1].
   */
  class Colormap
  {
  public:
    explicit Colormap(ColormapKind kind);

    /// The colour at @p t; the categorical map gives category
    /// floor(t * n_categories()).
    Color
    operator()(double t) const;

    ColormapKind
    kind() const
    {
      return kind_;
    }

    /// Colour @p index of the categorical palette (cyclic).
    static Color
    category(std::size_t index);

    /// Number of distinct categorical colours before they repeat.
    static std::size_t
    n_categories();

  private:
    ColormapKind kind_;
  };

  /**
   * CIE 1976 lightness L* in [0, 100] of an sRGB colour:
   * \f$L^* = 116 f(Y) - 16\f$ with Y the D65 luminance of the linearized
   * components (IEC 61966-2-1) and \f$f(Y) = Y^{1/3}\f$ above
   * \f$(6/29)^3\f$, linear below.
   */
  double
  cie_lightness(const Color &colour);
} // namespace render
