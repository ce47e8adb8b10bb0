// The replay server: one thread answers every request (app/replay/
// http_server.*) and draws every frame, so the OSMesa context stays on the
// thread that made it, and SIGINT or SIGTERM stop it between two requests.
#include "app/replay/replay_server.h"

#include "app/exit_codes.h"
#include "app/replay/http_server.h"
#include "app/replay/replay_page.h"
#include "app/replay/replay_session.h"
#include "render/backends/png_file.h"

#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <memory>

namespace app
{
  namespace
  {
    /// Names a request's Host may carry when the server listens on the
    /// loopback: anything else is a DNS-rebinding page, refused.
    bool
    loopback_host(const std::string &host)
    {
      // "[::1]:8080", "[::1]", "127.0.0.1:8080", "localhost".
      const std::string name = host.rfind('[', 0) == 0
                                 ? host.substr(0, host.find(']') + 1)
                                 : host.substr(0, host.find(':'));
      return name == "127.0.0.1" || name == "localhost" || name == "[::1]";
    }
  } // namespace

  int
  serve(const ReplayOptions                &options,
        const RunFolder                    &run,
        const std::pair<unsigned, unsigned> size)
  {
    // SIGINT and SIGTERM become readable on a descriptor the server polls.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
    const int stop_fd = signalfd(-1, &stop_signals, SFD_CLOEXEC);
    if (stop_fd < 0)
      {
        std::cerr << "heartloop: replay failed: no signal descriptor ("
                  << std::strerror(errno) << ")\n";
        return run_failure;
      }

    std::unique_ptr<ReplaySession> session;
    const auto                     with_session = [&] {
      if (!session)
        session = std::make_unique<ReplaySession>(run, size.first, size.second);
      return session.get();
    };
    const bool loopback = options.host == "127.0.0.1" ||
                          options.host == "localhost" || options.host == "::1";

    const auto answer = [&](const HttpRequest &request) {
      if (loopback && !loopback_host(request.header("host")))
        return HttpResponse::refusal(
          403, "this server answers only 127.0.0.1 and localhost");
      const bool get = request.method == "GET", post = request.method == "POST";
      HttpResponse response;
      if (request.path == "/" && get)
        {
          response.content_type = "text/html; charset=utf-8";
          response.body         = replay_page;
        }
      else if (request.path == "/state" && get)
        {
          response.content_type = "application/json";
          response.body         = with_session()->state(true).dump();
        }
      else if (request.path == "/frame" && post)
        {
          std::vector<render::InputEvent> events;
          try
            {
              const nlohmann::json body = nlohmann::json::parse(request.body);
              if (!body.is_object() || !body.contains("events"))
                throw std::invalid_argument(
                  "body: expected {\"events\": [...]}");
              events = ReplaySession::parse_events(body["events"], "events");
            }
          catch (const std::exception &error)
            {
              return HttpResponse::refusal(400,
                                           std::string("bad request: ") +
                                             error.what());
            }
          try
            {
              ReplaySession *replay = with_session();
              const auto png = render::encode_png(replay->next_frame(events));
              response.content_type = "image/png";
              response.body.assign(png.begin(), png.end());
              response.headers.emplace_back("X-Replay-State",
                                            replay->state().dump());
            }
          catch (const std::exception &error)
            {
              std::cerr << "replay: " << error.what() << '\n';
              return HttpResponse::refusal(500, error.what());
            }
        }
      else if (request.path == "/" || request.path == "/state" ||
               request.path == "/frame")
        {
          response = HttpResponse::refusal(405, "method not allowed");
          response.headers.emplace_back("Allow",
                                        request.path == "/frame" ? "POST"
                                                                 : "GET");
        }
      else
        response = HttpResponse::refusal(404, "not found");
      return response;
    };

    HttpServer     server;
    const unsigned port = server.bind(options.host, options.port);
    if (port == 0)
      {
        std::cerr << "heartloop: error: cannot listen on " << options.host
                  << ':' << options.port << " (in use, or not an address "
                  << "of this machine)\n";
        return run_failure;
      }
    if (!loopback)
      std::cerr << "replay: warning: listening on " << options.host
                << ": anyone who reaches this machine sees the run\n";
    std::cerr << "replay: " << run.folder().string() << ", " << run.n_states()
              << " saved states, frames " << size.first << 'x' << size.second
              << "; Ctrl-C stops\n";
    const std::string shown_host = options.host == "0.0.0.0" ? "127.0.0.1"
                                   : options.host.find(':') != std::string::npos
                                     ? "[" + options.host + "]" // IPv6
                                     : options.host;
    std::cout << "replay: http://" << shown_host << ':' << port << "/"
              << std::endl;

    server.serve(answer, stop_fd);
    session.reset();
    close(stop_fd);
    std::cerr << "replay: stopped\n";
    return success;
  }
} // namespace app
