// The --size WxH option of render and replay.
#pragma once

#include <string>
#include <utility>

namespace app
{
  /// "WxH" -> {W, H} with W in [min_width, max_size] and H in
  /// [min_height, max_size] [px]; throws std::runtime_error naming --size.
  std::pair<unsigned, unsigned>
  parse_size(const std::string &size,
             unsigned           min_width,
             unsigned           min_height,
             unsigned           max_size);
} // namespace app
