// Figure layout and drawing on an ImGui draw list.
#include "render/backends/figure_painter.h"

#include "render/core/axis_ticks.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <limits>
#include <vector>

namespace render
{
  namespace
  {
    ImU32
    to_imgui(const Color &c)
    {
      return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a));
    }

    constexpr ImU32 text_colour  = IM_COL32(20, 20, 20, 255);
    constexpr ImU32 frame_colour = IM_COL32(40, 40, 40, 255);
    constexpr ImU32 grid_colour  = IM_COL32(225, 225, 225, 255);

    /// Points per polyline call: keeps each draw command far below the
    /// 65536-vertex limit of ImGui's 16-bit indices.
    constexpr std::size_t polyline_chunk = 1024;

    /// Vertices after which the queued lines are drawn and a new ImGui frame
    /// starts (the OpenGL2 backend has no 32-bit or offset indices).
    constexpr int max_vertices_per_frame = 40000;

    struct Extent
    {
      double min = std::numeric_limits<double>::infinity();
      double max = -std::numeric_limits<double>::infinity();

      void
      include(const double v)
      {
        if (std::isfinite(v))
          {
            min = std::min(min, v);
            max = std::max(max, v);
          }
      }
    };

    AxisTicks
    axis_ticks(const Axis &axis, const Extent &data)
    {
      if (axis.min && axis.max)
        return ticks_within(*axis.min, *axis.max);
      const double lo = axis.min ? *axis.min : data.min;
      const double hi = axis.max ? *axis.max : data.max;
      if (!std::isfinite(lo) || !std::isfinite(hi))
        return nice_ticks(0, 1);
      return nice_ticks(lo, hi);
    }
  } // namespace

  void
  paint_figure(const Figure                        &figure,
               const FigureFonts                   &fonts,
               const ImVec2                         origin,
               const ImVec2                         extent,
               ImDrawList                          *draw_list,
               const std::function<ImDrawList *()> &flush)
  {
    ImDrawList *dl = draw_list;
    // 1. Axis ranges and ticks.
    Extent x_data, y_data;
    for (const Series &s : figure.series)
      {
        for (const double x : s.x)
          x_data.include(x);
        for (const double y : s.y)
          y_data.include(y);
      }
    for (const Marker &m : figure.markers)
      {
        x_data.include(m.x);
        y_data.include(m.y);
      }
    const AxisTicks x_ticks = axis_ticks(figure.x_axis, x_data);
    const AxisTicks y_ticks = axis_ticks(figure.y_axis, y_data);

    // 2. Layout: margins sized from the text they hold.
    const float fs             = fonts.size;
    const float title_size     = 1.25f * fs;
    const float pad            = 0.6f * fs;
    const float tick_length    = 0.4f * fs;
    float       widest_y_label = 0;
    for (const double v : y_ticks.values)
      widest_y_label = std::max(
        widest_y_label,
        fonts.text->CalcTextSizeA(fs, FLT_MAX, 0, y_ticks.label(v).c_str()).x);
    const float  left   = pad + fs + pad + widest_y_label + tick_length + pad;
    const float  bottom = tick_length + pad + fs + pad + fs + pad;
    const float  top    = pad + (figure.title.empty() ? 0 : title_size + pad);
    const float  right  = 2 * pad + 0.5f * widest_y_label;
    const ImVec2 p0(origin.x + left, origin.y + top);
    const ImVec2 p1(origin.x + extent.x - right, origin.y + extent.y - bottom);

    const auto to_pixel = [&](const double x, const double y) {
      const double u = (x - x_ticks.min) / (x_ticks.max - x_ticks.min);
      const double v = (y - y_ticks.min) / (y_ticks.max - y_ticks.min);
      return ImVec2(float(p0.x + u * (p1.x - p0.x)),
                    float(p1.y - v * (p1.y - p0.y)));
    };

    // 3. Grid, frame, ticks and their labels.
    for (const double v : x_ticks.values)
      {
        const float  px    = to_pixel(v, y_ticks.min).x;
        const auto   label = x_ticks.label(v);
        const ImVec2 size =
          fonts.text->CalcTextSizeA(fs, FLT_MAX, 0, label.c_str());
        dl->AddLine(ImVec2(px, p0.y), ImVec2(px, p1.y), grid_colour, 1.0f);
        dl->AddLine(ImVec2(px, p1.y),
                    ImVec2(px, p1.y + tick_length),
                    frame_colour,
                    1.5f);
        dl->AddText(fonts.text,
                    fs,
                    ImVec2(px - size.x / 2, p1.y + tick_length + pad / 2),
                    text_colour,
                    label.c_str());
      }
    for (const double v : y_ticks.values)
      {
        const float  py    = to_pixel(x_ticks.min, v).y;
        const auto   label = y_ticks.label(v);
        const ImVec2 size =
          fonts.text->CalcTextSizeA(fs, FLT_MAX, 0, label.c_str());
        dl->AddLine(ImVec2(p0.x, py), ImVec2(p1.x, py), grid_colour, 1.0f);
        dl->AddLine(ImVec2(p0.x - tick_length, py),
                    ImVec2(p0.x, py),
                    frame_colour,
                    1.5f);
        dl->AddText(fonts.text,
                    fs,
                    ImVec2(p0.x - tick_length - pad / 2 - size.x,
                           py - size.y / 2),
                    text_colour,
                    label.c_str());
      }

    // 4. Data, clipped to the plot area.
    dl->PushClipRect(p0, p1, true);
    for (const Series &s : figure.series)
      {
        const std::size_t   n = std::min(s.x.size(), s.y.size());
        std::vector<ImVec2> points;
        for (std::size_t begin = 0; begin + 1 < n; begin += polyline_chunk)
          {
            const std::size_t end = std::min(n, begin + polyline_chunk + 1);
            points.clear();
            for (std::size_t k = begin; k < end; ++k)
              points.push_back(to_pixel(s.x[k], s.y[k]));
            dl->AddPolyline(points.data(),
                            int(points.size()),
                            to_imgui(s.color),
                            ImDrawFlags_None,
                            s.line_width);
            if (flush && dl->VtxBuffer.Size > max_vertices_per_frame)
              {
                dl->PopClipRect();
                dl = flush();
                dl->PushClipRect(p0, p1, true);
              }
          }
      }
    dl->PopClipRect();
    dl->PushClipRect(p0, p1, true);
    for (const Marker &m : figure.markers)
      {
        dl->AddCircleFilled(to_pixel(m.x, m.y),
                            m.radius,
                            to_imgui(m.color),
                            24);
        dl->AddCircle(to_pixel(m.x, m.y), m.radius, frame_colour, 24, 1.5f);
      }
    dl->PopClipRect();
    dl->AddRect(p0, p1, frame_colour, 0, ImDrawFlags_None, 1.5f);

    // 5. Axis labels and title.
    {
      const ImVec2 size =
        fonts.text->CalcTextSizeA(fs, FLT_MAX, 0, figure.x_axis.label.c_str());
      dl->AddText(fonts.text,
                  fs,
                  ImVec2((p0.x + p1.x - size.x) / 2,
                         origin.y + extent.y - pad - fs),
                  text_colour,
                  figure.x_axis.label.c_str());
    }
    {
      // Drawn horizontally around the image centre (ImGui culls glyphs
      // outside the image), then turned a quarter counter-clockwise and
      // moved to the left margin.
      const ImVec2 size =
        fonts.text->CalcTextSizeA(fs, FLT_MAX, 0, figure.y_axis.label.c_str());
      const ImVec2 middle(origin.x + extent.x / 2.0f,
                          origin.y + extent.y / 2.0f);
      const ImVec2 centre(origin.x + pad + fs / 2, (p0.y + p1.y) / 2);
      const int    first = dl->VtxBuffer.Size;
      dl->AddText(fonts.text,
                  fs,
                  ImVec2(middle.x - size.x / 2, middle.y - size.y / 2),
                  text_colour,
                  figure.y_axis.label.c_str());
      for (int i = first; i < dl->VtxBuffer.Size; ++i)
        {
          ImVec2      &p = dl->VtxBuffer[i].pos;
          const ImVec2 d(p.x - middle.x, p.y - middle.y);
          p = ImVec2(centre.x + d.y, centre.y - d.x);
        }
    }
    if (!figure.title.empty())
      {
        const ImVec2 size = fonts.title->CalcTextSizeA(title_size,
                                                       FLT_MAX,
                                                       0,
                                                       figure.title.c_str());
        dl->AddText(fonts.title,
                    title_size,
                    ImVec2((p0.x + p1.x - size.x) / 2, origin.y + pad),
                    text_colour,
                    figure.title.c_str());
      }

    // 6. Legend in the upper right corner of the plot area.
    std::vector<const Series *> listed;
    for (const Series &s : figure.series)
      if (!s.label.empty())
        listed.push_back(&s);
    if (!listed.empty())
      {
        const float sample = 2 * fs;
        float       widest = 0;
        for (const Series *s : listed)
          widest = std::max(
            widest,
            fonts.text->CalcTextSizeA(fs, FLT_MAX, 0, s->label.c_str()).x);
        const float  row = 1.3f * fs;
        const ImVec2 size(pad + sample + pad + widest + pad,
                          pad + row * listed.size() + pad / 2);
        // The corner of the plot area where the legend hides the fewest
        // data points; upper right on ties.
        const std::array<ImVec2, 4> corners = {
          ImVec2(p1.x - pad - size.x, p0.y + pad),
          ImVec2(p0.x + pad, p0.y + pad),
          ImVec2(p1.x - pad - size.x, p1.y - pad - size.y),
          ImVec2(p0.x + pad, p1.y - pad - size.y)};
        ImVec2      corner = corners[0];
        std::size_t fewest = std::numeric_limits<std::size_t>::max();
        for (const ImVec2 &candidate : corners)
          {
            std::size_t hidden = 0;
            for (const Series &s : figure.series)
              for (std::size_t k = 0; k < std::min(s.x.size(), s.y.size()); ++k)
                {
                  const ImVec2 q = to_pixel(s.x[k], s.y[k]);
                  hidden += q.x >= candidate.x && q.x <= candidate.x + size.x &&
                            q.y >= candidate.y && q.y <= candidate.y + size.y;
                }
            if (hidden < fewest)
              {
                fewest = hidden;
                corner = candidate;
              }
          }
        dl->AddRectFilled(corner,
                          ImVec2(corner.x + size.x, corner.y + size.y),
                          IM_COL32(255, 255, 255, 230));
        dl->AddRect(corner,
                    ImVec2(corner.x + size.x, corner.y + size.y),
                    IM_COL32(160, 160, 160, 255));
        for (std::size_t i = 0; i < listed.size(); ++i)
          {
            const float y = corner.y + pad + row * i + fs / 2;
            dl->AddLine(ImVec2(corner.x + pad, y),
                        ImVec2(corner.x + pad + sample, y),
                        to_imgui(listed[i]->color),
                        std::max(2.0f, listed[i]->line_width));
            dl->AddText(fonts.text,
                        fs,
                        ImVec2(corner.x + 2 * pad + sample, y - fs / 2),
                        text_colour,
                        listed[i]->label.c_str());
          }
      }
  }
} // namespace render
