// Colormap anchors and their interpolation in linear light.
#include "render/core/colormap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace render
{
  namespace
  {
    using Rgb = std::array<double, 3>;

    double
    to_linear(const double c)
    {
      return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    }

    double
    to_srgb(const double c)
    {
      return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
    }

    // Equally spaced sRGB anchors. The sequential one runs through violet,
    // blue, teal, green and yellow in the manner of viridis (van der Walt
    // and Smith 2015), with anchors approximated by hand so that each has a
    // higher luminance than the one before.
    constexpr std::array<Rgb, 9> sequential_anchors = {{{{0.27, 0.00, 0.33}},
                                                        {{0.28, 0.14, 0.46}},
                                                        {{0.23, 0.32, 0.55}},
                                                        {{0.17, 0.45, 0.56}},
                                                        {{0.13, 0.57, 0.55}},
                                                        {{0.13, 0.66, 0.52}},
                                                        {{0.37, 0.79, 0.38}},
                                                        {{0.65, 0.86, 0.21}},
                                                        {{0.99, 0.91, 0.14}}}};

    // Blue and red ends of equal lightness (L* about 38), near-white centre.
    constexpr std::array<Rgb, 5> diverging_anchors = {{{{0.23, 0.30, 0.75}},
                                                       {{0.55, 0.66, 0.95}},
                                                       {{0.96, 0.96, 0.96}},
                                                       {{0.94, 0.60, 0.50}},
                                                       {{0.71, 0.02, 0.15}}}};

    // Okabe and Ito (2008), without black and grey; strongest contrast
    // between neighbouring tags first.
    constexpr std::array<Color, 7> categories = {{palette::blue,
                                                  palette::orange,
                                                  palette::green,
                                                  palette::purple,
                                                  palette::sky_blue,
                                                  palette::vermillion,
                                                  palette::yellow}};

    template <std::size_t n>
    Color
    interpolate(const std::array<Rgb, n> &anchors, const double t)
    {
      const double s =
        (std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0)) * (n - 1);
      const auto   k     = std::min(std::size_t(s), n - 2);
      const double alpha = s - k;
      Rgb          mixed;
      for (unsigned c = 0; c < 3; ++c)
        mixed[c] = to_srgb((1 - alpha) * to_linear(anchors[k][c]) +
                           alpha * to_linear(anchors[k + 1][c]));
      return Color{float(mixed[0]), float(mixed[1]), float(mixed[2])};
    }
  } // namespace

  Colormap::Colormap(const ColormapKind kind)
      : kind_(kind)
  {
  }

  Color
  Colormap::operator()(const double t) const
  {
    switch (kind_)
      {
        case ColormapKind::sequential:
          return interpolate(sequential_anchors, t);
        case ColormapKind::diverging:
          return interpolate(diverging_anchors, t);
        case ColormapKind::categorical:
          break;
      }
    const double clamped = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0);
    return category(std::min(std::size_t(clamped * categories.size()),
                             categories.size() - 1));
  }

  Color
  Colormap::category(const std::size_t index)
  {
    return categories[index % categories.size()];
  }

  std::size_t
  Colormap::n_categories()
  {
    return categories.size();
  }

  double
  cie_lightness(const Color &colour)
  {
    const double y = 0.2126 * to_linear(colour.r) +
                     0.7152 * to_linear(colour.g) +
                     0.0722 * to_linear(colour.b);
    constexpr double delta = 6.0 / 29.0;
    const double     f     = y > delta * delta * delta
                               ? std::cbrt(y)
                               : y / (3 * delta * delta) + 4.0 / 29.0;
    return 116 * f - 16;
  }
} // namespace render
