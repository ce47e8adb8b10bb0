// The replay's input events from JSON (the server's /input body, a
// --script frame): apart from the session, so that a fuzz target
// (tests/fuzz/fuzz_replay_events.cc) links the parse without OpenGL.
#include "app/replay/replay_session.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

namespace app
{
  std::vector<render::InputEvent>
  ReplaySession::parse_events(const nlohmann::json &events,
                              const std::string    &where)
  {
    using Type                                     = render::InputEvent::Type;
    static const std::map<std::string, Type> types = {
      {"mouse_move", Type::mouse_move},
      {"mouse_down", Type::mouse_down},
      {"mouse_up", Type::mouse_up},
      {"wheel", Type::wheel},
      {"key_down", Type::key_down},
      {"key_up", Type::key_up},
      {"text", Type::text}};
    if (!events.is_array())
      throw std::invalid_argument(where + ": not an array of events");
    if (events.size() > 1000)
      throw std::invalid_argument(where + ": more than 1000 events");
    std::vector<render::InputEvent> parsed;
    for (std::size_t i = 0; i < events.size(); ++i)
      {
        const std::string at = where + "[" + std::to_string(i) + "]";
        const auto       &in = events[i];
        if (!in.is_object())
          throw std::invalid_argument(at + ": not an object");
        const auto number =
          [&](const char *name, const double low, const double high) -> float {
          if (!in.contains(name))
            throw std::invalid_argument(at + "." + name + ": missing");
          if (!in[name].is_number() || !(in[name].get<double>() >= low) ||
              !(in[name].get<double>() <= high))
            throw std::invalid_argument(at + "." + name +
                                        ": not a number in [" +
                                        std::to_string(int(low)) + ", " +
                                        std::to_string(int(high)) + "]");
          return in[name].get<float>();
        };
        const auto text = [&](const char *name) {
          if (!in.contains(name) || !in[name].is_string() ||
              in[name].get<std::string>().size() > 32)
            throw std::invalid_argument(at + "." + name +
                                        ": not a string of up to 32 bytes");
          return in[name].get<std::string>();
        };
        // The entries of each type; anything else is refused.
        static const std::map<Type, std::vector<std::string>> keys = {
          {Type::mouse_move, {"type", "x", "y"}},
          {Type::mouse_down, {"type", "x", "y", "button"}},
          {Type::mouse_up, {"type", "x", "y", "button"}},
          {Type::wheel, {"type", "x", "y", "dy"}},
          {Type::key_down, {"type", "key"}},
          {Type::key_up, {"type", "key"}},
          {Type::text, {"type", "text"}}};
        render::InputEvent event;
        const auto         type = in.contains("type") && in["type"].is_string()
                                    ? types.find(in["type"].get<std::string>())
                                    : types.end();
        if (type == types.end())
          throw std::invalid_argument(
            at + ".type: expected mouse_move, mouse_down, mouse_up, wheel, "
                 "key_down, key_up or text");
        event.type = type->second;
        for (const auto &entry : in.items())
          {
            const auto &known = keys.at(event.type);
            if (std::find(known.begin(), known.end(), entry.key()) ==
                known.end())
              throw std::invalid_argument(at + "." + entry.key() +
                                          ": not an entry of " +
                                          in["type"].get<std::string>());
          }
        switch (event.type)
          {
            case Type::mouse_down:
            case Type::mouse_up:
              if (!in.contains("button") || !in["button"].is_number_integer())
                throw std::invalid_argument(at + ".button: not 0 (left), 1 "
                                                 "(right) or 2 (middle)");
              event.button = static_cast<int>(number("button", 0, 2));
              [[fallthrough]];
            case Type::mouse_move:
              event.x = number("x", -1e4, 1e4);
              event.y = number("y", -1e4, 1e4);
              break;
            case Type::wheel:
              event.x     = number("x", -1e4, 1e4);
              event.y     = number("y", -1e4, 1e4);
              event.wheel = number("dy", -100, 100);
              break;
            case Type::key_down:
            case Type::key_up:
              event.key = text("key");
              break;
            case Type::text:
              event.text = text("text");
              break;
          }
        parsed.push_back(event);
      }
    return parsed;
  }
} // namespace app
