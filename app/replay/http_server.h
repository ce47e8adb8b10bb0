// A small HTTP/1.1 server for heartloop replay: one thread, non-blocking
// sockets under poll(), so that no client, however slow, holds another up,
// and every connection has a deadline. Bodies come with Content-Length only.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace app
{
  struct HttpRequest
  {
    std::string method;
    std::string path; ///< the target without its query
    std::string version;
    /// Names in lower case; a repeated header keeps its last value.
    std::map<std::string, std::string> headers;
    std::string                        body;

    /// The value of header @p name (lower case), or "".
    std::string
    header(const std::string &name) const;
  };

  struct HttpResponse
  {
    int         status       = 200;
    std::string content_type = "text/plain";
    std::string body;
    std::vector<std::pair<std::string, std::string>> headers;
    bool                                             close = false;

    /// A plain-text answer "replay: <text>\n" with @p status, closing.
    static HttpResponse
    refusal(int status, const std::string &text);
  };

  /// What a server accepts; the defaults are those of heartloop replay.
  struct HttpLimits
  {
    std::size_t max_header_bytes = 16 * 1024;
    std::size_t max_body_bytes   = 256 * 1024;
    std::size_t max_connections  = 32;
    /// A request, headers and body, arrives within this of its first byte.
    std::chrono::milliseconds request_timeout{10000};
    /// A connection with no byte for this long is closed (between requests
    /// silently, within one with 408).
    std::chrono::milliseconds idle_timeout{5000};
    /// An answer is taken by the client within this.
    std::chrono::milliseconds write_timeout{10000};
  };

  /// Reads one request from the bytes of a connection as they come.
  class HttpRequestReader
  {
  public:
    enum class Status
    {
      incomplete,
      complete,
      refused
    };

    explicit HttpRequestReader(const HttpLimits &limits);

    /// Appends @p bytes and parses what it can.
    Status
    add(std::string_view bytes);

    /// Whether any byte of a request has come.
    bool
    started() const;

    Status
    status() const;

    /// The request, once add() said complete.
    const HttpRequest &
    request() const;

    /// The answer to a refused request (400, 413, 431, 501), closing.
    const HttpResponse &
    refusal() const;

    /// Starts over for the connection's next request, keeping the bytes
    /// that came after this one.
    void
    next();

  private:
    Status
    parse();

    Status
    refuse(int status, const std::string &text);

    HttpLimits   limits_;
    std::string  buffer_;
    std::size_t  scanned_     = 0; ///< of buffer_, for the headers' end
    std::size_t  body_start_  = 0; ///< 0 until the headers are read
    std::size_t  body_length_ = 0;
    Status       status_      = Status::incomplete;
    HttpRequest  request_;
    HttpResponse refusal_;
  };

  class HttpServer
  {
  public:
    using Handler = std::function<HttpResponse(const HttpRequest &)>;

    explicit HttpServer(HttpLimits limits = {});
    ~HttpServer();
    HttpServer(const HttpServer &) = delete;
    HttpServer &
    operator=(const HttpServer &) = delete;

    /// Listens on @p host : @p port (0: a free port). @return the port, or 0
    /// if the address is taken or not this machine's.
    unsigned
    bind(const std::string &host, unsigned port);

    /// Answers requests with @p handler until @p stop_fd (a signalfd, say)
    /// is readable. A handler that throws gives a 500 with its message.
    void
    serve(const Handler &handler, int stop_fd);

  private:
    using Clock = std::chrono::steady_clock;

    struct Connection
    {
      int               socket;
      HttpRequestReader reader;
      std::string       answer;          ///< still to write
      std::size_t       written     = 0; ///< of answer
      bool              close_after = false;
      /// Answered and shut for writing: what the client still sends is
      /// read and dropped until it closes, so that closing with unread
      /// bytes does not reset the connection before the answer is read.
      bool              draining = false;
      Clock::time_point last_byte;     ///< the idle deadline counts from it
      Clock::time_point request_start; ///< of the request being read
      Clock::time_point write_start;
    };

    void
    accept_connections();

    // Each returns false when the connection is to be closed.

    /// Reads what @p connection has sent, then answer().
    bool
    read_from(Connection &connection, const Handler &handler);

    /// Answers the request read in full, if there is one.
    bool
    answer(Connection &connection, const Handler &handler);

    /// Writes what the socket takes of the answer; once all is written,
    /// answer() the next request.
    bool
    write_to(Connection &connection, const Handler &handler);

    /// Whether @p connection has outlived a deadline: it is to be closed
    /// (a request coming too slowly is answered 408 first, then closed).
    bool
    expired(Connection &connection, Clock::time_point now);

    void
    queue_answer(Connection &connection, const HttpResponse &response);

    HttpLimits              limits_;
    int                     listener_ = -1;
    Clock::time_point       listener_paused_until_{};
    std::vector<Connection> connections_;
  };
} // namespace app
