// --size WxH.
#include "app/outputs/size_option.h"

#include <sstream>
#include <stdexcept>

namespace app
{
  std::pair<unsigned, unsigned>
  parse_size(const std::string &size,
             const unsigned     min_width,
             const unsigned     min_height,
             const unsigned     max_size)
  {
    unsigned           width = 0, height = 0;
    char               x = 0;
    std::string        rest;
    std::istringstream in(size);
    if (!(in >> width >> x >> height) || (x != 'x' && x != 'X') ||
        (in >> rest) || width < min_width || width > max_size ||
        height < min_height || height > max_size)
      throw std::runtime_error("--size " + size + ": expected WxH, width " +
                               std::to_string(min_width) + " to " +
                               std::to_string(max_size) + " and height " +
                               std::to_string(min_height) + " to " +
                               std::to_string(max_size) + " px");
    return {width, height};
  }
} // namespace app
