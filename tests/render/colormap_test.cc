// Colormaps: endpoints, lightness order, clamping, distinct categories.
#include "render/core/colormap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

namespace
{
  constexpr int n_samples = 256;

  double
  lightness_at(const render::Colormap &colormap, const int k)
  {
    return render::cie_lightness(colormap(double(k) / (n_samples - 1)));
  }
} // namespace

TEST(Colormap, LightnessOfBlackWhiteAndGrey)
{
  EXPECT_NEAR(render::cie_lightness({0, 0, 0}), 0, 1e-9);
  EXPECT_NEAR(render::cie_lightness({1, 1, 1}), 100, 1e-6);
  // sRGB 0.5 is 21.4 % luminance, L* 53.4.
  EXPECT_NEAR(render::cie_lightness({0.5f, 0.5f, 0.5f}), 53.39, 0.05);
}

TEST(Colormap, SequentialRunsFromDarkVioletToLightYellow)
{
  const render::Colormap map(render::ColormapKind::sequential);
  const render::Color    low = map(0), high = map(1);
  EXPECT_LT(render::cie_lightness(low), 20);
  EXPECT_GT(render::cie_lightness(high), 88);
  EXPECT_GT(low.b, low.g);   // violet
  EXPECT_GT(high.r, high.b); // yellow
  EXPECT_GT(high.g, high.b);
}

TEST(Colormap, SequentialLightnessRisesMonotonically)
{
  const render::Colormap map(render::ColormapKind::sequential);
  for (int k = 1; k < n_samples; ++k)
    EXPECT_GT(lightness_at(map, k), lightness_at(map, k - 1)) << "k = " << k;
}

TEST(Colormap, DivergingIsBlueWhiteRedWithEqualEnds)
{
  const render::Colormap map(render::ColormapKind::diverging);
  const render::Color    low = map(0), middle = map(0.5), high = map(1);
  EXPECT_GT(low.b, low.r + 0.3f);
  EXPECT_GT(high.r, high.b + 0.3f);
  EXPECT_GT(std::min({middle.r, middle.g, middle.b}), 0.93f);
  EXPECT_NEAR(render::cie_lightness(low), render::cie_lightness(high), 2.0);
  for (int k = 1; k < n_samples; ++k)
    {
      const double step = lightness_at(map, k) - lightness_at(map, k - 1);
      if (k < n_samples / 2)
        {
          EXPECT_GT(step, 0) << "k = " << k;
        }
      else if (k > n_samples / 2)
        {
          EXPECT_LT(step, 0) << "k = " << k;
        }
    }
}

TEST(Colormap, ClampsOutOfRangeAndNan)
{
  for (const auto kind : {render::ColormapKind::sequential,
                          render::ColormapKind::diverging,
                          render::ColormapKind::categorical})
    {
      const render::Colormap map(kind);
      const auto same = [](const render::Color &a, const render::Color &b) {
        return a.r == b.r && a.g == b.g && a.b == b.b;
      };
      EXPECT_TRUE(same(map(-3), map(0)));
      EXPECT_TRUE(same(map(7), map(1)));
      EXPECT_TRUE(same(map(std::nan("")), map(0)));
    }
}

TEST(Colormap, CategoriesAreDistinctAndCycle)
{
  std::set<std::tuple<float, float, float>> seen;
  for (std::size_t k = 0; k < render::Colormap::n_categories(); ++k)
    {
      const render::Color c = render::Colormap::category(k);
      seen.insert({c.r, c.g, c.b});
    }
  EXPECT_EQ(seen.size(), render::Colormap::n_categories());
  const render::Color first = render::Colormap::category(0);
  const render::Color again =
    render::Colormap::category(render::Colormap::n_categories());
  EXPECT_EQ(first.r, again.r);
  EXPECT_EQ(first.g, again.g);
  EXPECT_EQ(first.b, again.b);
}
