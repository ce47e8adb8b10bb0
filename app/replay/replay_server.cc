// The replay server (cpp-httplib). All OpenGL work happens on one render
// thread: OSMesa contexts belong to a thread, the server's request threads
// hand it jobs.
#include "app/replay/replay_server.h"

#include "app/exit_codes.h"
#include "app/outputs/size_option.h"
#include "app/replay/replay_page.h"
#include "app/replay/replay_session.h"
#include "render/backends/png_file.h"
#include "solver/core/input_error.h"
#include "solver/io/atomic_file.h"

#include <httplib.h>
#include <nlohmann/json.hpp>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <functional>
#include <future>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>


namespace app
{
  namespace fs = std::filesystem;

  namespace
  {
    /// Runs jobs one after another on a thread of its own.
    class RenderThread
    {
    public:
      RenderThread()
          : thread_([this] { loop(); })
      {
      }

      ~RenderThread()
      {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          stopping_ = true;
        }
        wake_.notify_one();
        thread_.join();
      }

      /// Runs @p job on the render thread and waits for it; rethrows.
      template <typename Result>
      Result
      run(std::function<Result()> job)
      {
        // Shared: the render thread may still be leaving task() when the
        // caller, woken by the future, returns.
        auto task =
          std::make_shared<std::packaged_task<Result()>>(std::move(job));
        std::future<Result> result = task->get_future();
        {
          std::lock_guard<std::mutex> lock(mutex_);
          jobs_.emplace_back([task] { (*task)(); });
        }
        wake_.notify_one();
        return result.get();
      }

    private:
      void
      loop()
      {
        for (;;)
          {
            std::function<void()> job;
            {
              std::unique_lock<std::mutex> lock(mutex_);
              wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
              if (jobs_.empty())
                return;
              job = std::move(jobs_.front());
              jobs_.pop_front();
            }
            job();
          }
      }

      std::mutex                        mutex_;
      std::condition_variable           wake_;
      std::deque<std::function<void()>> jobs_;
      bool                              stopping_ = false;
      std::thread                       thread_;
    };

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
    // SIGINT and SIGTERM go to one waiting thread, which stops the server.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

    RenderThread                   renderer;
    std::unique_ptr<ReplaySession> session;
    const auto                     with_session = [&] {
      if (!session)
        session = std::make_unique<ReplaySession>(run, size.first, size.second);
      return session.get();
    };

    httplib::Server server;
    server.set_payload_max_length(256 * 1024);
    // SO_REUSEADDR only: httplib's default adds SO_REUSEPORT, with which a
    // second replay on the same port would share it silently.
    server.set_socket_options([](const socket_t socket) {
      const int yes = 1;
      setsockopt(socket, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    const bool loopback = options.host == "127.0.0.1" ||
                          options.host == "localhost" || options.host == "::1";
    server.set_pre_routing_handler(
      [&](const httplib::Request &request, httplib::Response &response) {
        response.set_header("X-Content-Type-Options", "nosniff");
        response.set_header("Cache-Control", "no-store");
        if (loopback && !loopback_host(request.get_header_value("Host")))
          {
            response.status = 403;
            response.set_content("replay: this server answers only "
                                 "127.0.0.1 and localhost\n",
                                 "text/plain");
            return httplib::Server::HandlerResponse::Handled;
          }
        return httplib::Server::HandlerResponse::Unhandled;
      });
    server.Get("/", [](const httplib::Request &, httplib::Response &response) {
      response.set_content(replay_page, "text/html; charset=utf-8");
    });
    server.Get("/state",
               [&](const httplib::Request &, httplib::Response &response) {
                 const std::string state = renderer.run<std::string>(
                   [&] { return with_session()->state(true).dump(); });
                 response.set_content(state, "application/json");
               });
    server.Post(
      "/frame",
      [&](const httplib::Request &request, httplib::Response &response) {
        std::vector<render::InputEvent> events;
        try
          {
            const nlohmann::json body = nlohmann::json::parse(request.body);
            if (!body.is_object() || !body.contains("events"))
              throw std::invalid_argument("body: expected {\"events\": [...]}");
            events = ReplaySession::parse_events(body["events"], "events");
          }
        catch (const std::exception &error)
          {
            response.status = 400;
            response.set_content(std::string("replay: bad request: ") +
                                   error.what() + "\n",
                                 "text/plain");
            return;
          }
        try
          {
            std::string state;
            const auto  png = renderer.run<std::vector<std::uint8_t>>([&] {
              ReplaySession *replay = with_session();
              const auto bytes = render::encode_png(replay->next_frame(events));
              state            = replay->state().dump();
              return bytes;
            });
            response.set_header("X-Replay-State", state);
            response.set_content(reinterpret_cast<const char *>(png.data()),
                                 png.size(),
                                 "image/png");
          }
        catch (const std::exception &error)
          {
            response.status = 500;
            response.set_content(std::string("replay: ") + error.what() + "\n",
                                 "text/plain");
            std::cerr << "replay: " << error.what() << '\n';
          }
      });

    int port = static_cast<int>(options.port);
    if (port == 0)
      port = server.bind_to_any_port(options.host);
    else if (!server.bind_to_port(options.host, port))
      port = -1;
    if (port <= 0)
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
    const std::string shown_host =
      options.host == "0.0.0.0" ? "127.0.0.1" : options.host;
    std::cout << "replay: http://" << shown_host << ':' << port << "/"
              << std::endl;

    // The stopper calls stop() until listen has returned: httplib's stop()
    // does nothing before the server runs, and a signal may come that early.
    std::atomic<bool> signalled{false}, listen_done{false};
    std::thread       stopper([&] {
      int signal = 0;
      sigwait(&stop_signals, &signal);
      signalled = true;
      while (!listen_done)
        {
          server.stop();
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    });
    const bool        listened = server.listen_after_bind();
    listen_done                = true;
    const bool failed          = !listened && !signalled;
    if (!signalled)
      pthread_kill(stopper.native_handle(), SIGTERM); // wake it to end
    stopper.join();
    renderer.run<int>([&] {
      session.reset();
      return 0;
    });
    if (failed)
      {
        std::cerr << "heartloop: replay failed: the server stopped "
                     "listening\n";
        return run_failure;
      }
    std::cerr << "replay: stopped\n";
    return success;
  }
} // namespace app
