#include "app/replay/http_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>

namespace app
{
  namespace
  {
    const char *
    reason(const int status)
    {
      switch (status)
        {
          case 200:
            return "OK";
          case 400:
            return "Bad Request";
          case 403:
            return "Forbidden";
          case 404:
            return "Not Found";
          case 405:
            return "Method Not Allowed";
          case 408:
            return "Request Timeout";
          case 411:
            return "Length Required";
          case 413:
            return "Payload Too Large";
          case 431:
            return "Request Header Fields Too Large";
          case 500:
            return "Internal Server Error";
          case 501:
            return "Not Implemented";
          case 503:
            return "Service Unavailable";
          default:
            return "Unknown";
        }
    }

    std::string
    lower_case(std::string text)
    {
      for (char &c : text)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return text;
    }

    std::string
    trimmed(const std::string &text)
    {
      const auto first = text.find_first_not_of(" \t");
      if (first == std::string::npos)
        return "";
      return text.substr(first, text.find_last_not_of(" \t") - first + 1);
    }

    /// A header name is a token (RFC 9110 5.6.2).
    bool
    is_token(const std::string &name)
    {
      return !name.empty() &&
             std::all_of(name.begin(), name.end(), [](const char c) {
               return std::isalnum(static_cast<unsigned char>(c)) ||
                      std::strchr("!#$%&'*+-.^_`|~", c) != nullptr;
             });
    }

    std::string
    serialized(const HttpResponse &response, const bool close)
    {
      std::string head = "HTTP/1.1 " + std::to_string(response.status) + " " +
                         reason(response.status) + "\r\n";
      head += "Content-Type: " + response.content_type + "\r\n";
      head +=
        "Content-Length: " + std::to_string(response.body.size()) + "\r\n";
      head += "X-Content-Type-Options: nosniff\r\nCache-Control: no-store\r\n";
      for (const auto &[name, value] : response.headers)
        head += name + ": " + value + "\r\n";
      head +=
        close ? "Connection: close\r\n\r\n" : "Connection: keep-alive\r\n\r\n";
      return head + response.body;
    }

    void
    set_non_blocking(const int socket)
    {
      fcntl(socket, F_SETFL, fcntl(socket, F_GETFL, 0) | O_NONBLOCK);
    }
  } // namespace

  std::string
  HttpRequest::header(const std::string &name) const
  {
    const auto found = headers.find(name);
    return found == headers.end() ? "" : found->second;
  }

  HttpResponse
  HttpResponse::refusal(const int status, const std::string &text)
  {
    HttpResponse response;
    response.status = status;
    response.body   = "replay: " + text + "\n";
    response.close  = true;
    return response;
  }


  HttpRequestReader::HttpRequestReader(const HttpLimits &limits)
      : limits_(limits)
  {
  }

  HttpRequestReader::Status
  HttpRequestReader::add(const std::string_view bytes)
  {
    if (status_ != Status::incomplete)
      return status_;
    buffer_.append(bytes);
    return parse();
  }

  bool
  HttpRequestReader::started() const
  {
    return !buffer_.empty();
  }

  HttpRequestReader::Status
  HttpRequestReader::status() const
  {
    return status_;
  }

  const HttpRequest &
  HttpRequestReader::request() const
  {
    return request_;
  }

  const HttpResponse &
  HttpRequestReader::refusal() const
  {
    return refusal_;
  }

  void
  HttpRequestReader::next()
  {
    buffer_.erase(0, body_start_ + body_length_);
    body_start_  = 0;
    body_length_ = 0;
    scanned_     = 0;
    status_      = Status::incomplete;
    request_     = HttpRequest();
    if (!buffer_.empty())
      parse();
  }

  HttpRequestReader::Status
  HttpRequestReader::refuse(const int status, const std::string &text)
  {
    refusal_       = HttpResponse::refusal(status, text);
    return status_ = Status::refused;
  }

  HttpRequestReader::Status
  HttpRequestReader::parse()
  {
    if (body_start_ == 0)
      {
        // Lines end with CRLF; a bare LF is read as one too (RFC 9112 2.2).
        // The search resumes where the last one stopped: a client sending
        // its headers a byte at a time costs linear time, not quadratic.
        std::size_t end = buffer_.find("\n\r\n", scanned_);
        std::size_t gap = 3;
        if (const std::size_t bare = buffer_.find("\n\n", scanned_);
            bare != std::string::npos && bare < end)
          end = bare, gap = 2;
        scanned_ = buffer_.size() < 3 ? 0 : buffer_.size() - 3;
        if (end == std::string::npos)
          return buffer_.size() > limits_.max_header_bytes
                   ? refuse(431,
                            "headers longer than " +
                              std::to_string(limits_.max_header_bytes) +
                              " bytes")
                   : Status::incomplete;
        if (end + 1 > limits_.max_header_bytes)
          return refuse(431,
                        "headers longer than " +
                          std::to_string(limits_.max_header_bytes) + " bytes");

        std::vector<std::string> lines;
        for (std::size_t start = 0; start <= end;)
          {
            std::size_t stop = buffer_.find('\n', start);
            std::string line = buffer_.substr(start, stop - start);
            if (!line.empty() && line.back() == '\r')
              line.pop_back();
            lines.push_back(line);
            start = stop + 1;
          }
        // The request line: METHOD SP TARGET SP VERSION.
        const std::string &first  = lines.front();
        const std::size_t  space1 = first.find(' ');
        const std::size_t  space2 = first.find(' ', space1 + 1);
        if (space1 == std::string::npos || space2 == std::string::npos ||
            first.find(' ', space2 + 1) != std::string::npos)
          return refuse(400, "bad request line");
        request_.method    = first.substr(0, space1);
        std::string target = first.substr(space1 + 1, space2 - space1 - 1);
        request_.version   = first.substr(space2 + 1);
        if (!is_token(request_.method) || target.empty() || target[0] != '/')
          return refuse(400, "bad request line");
        if (request_.version != "HTTP/1.1" && request_.version != "HTTP/1.0")
          return refuse(400, "expected HTTP/1.0 or HTTP/1.1");
        request_.path = target.substr(0, target.find('?'));

        for (std::size_t i = 1; i < lines.size(); ++i)
          {
            if (lines[i].empty())
              continue;
            const std::size_t colon = lines[i].find(':');
            const std::string name  = lines[i].substr(0, colon);
            if (colon == std::string::npos || !is_token(name))
              return refuse(400, "bad header line");
            const std::string key   = lower_case(name);
            const std::string value = trimmed(lines[i].substr(colon + 1));
            // Two lengths that differ would frame the body two ways.
            if (key == "content-length" && request_.headers.count(key) != 0 &&
                request_.headers[key] != value)
              return refuse(400, "two different Content-Length headers");
            request_.headers[key] = value;
          }

        if (request_.headers.count("transfer-encoding") != 0)
          return refuse(501, "send the body with Content-Length");
        const std::string length = request_.header("content-length");
        if (request_.headers.count("content-length") == 0)
          body_length_ = 0;
        else if (length.empty() || length.size() > 12 ||
                 !std::all_of(length.begin(), length.end(), [](const char c) {
                   return std::isdigit(static_cast<unsigned char>(c));
                 }))
          return refuse(400, "bad Content-Length");
        else
          body_length_ = std::stoull(length);
        if (body_length_ > limits_.max_body_bytes)
          return refuse(413,
                        "body over " +
                          std::to_string(limits_.max_body_bytes / 1024) +
                          " KiB");
        body_start_ = end + gap;
      }
    if (buffer_.size() < body_start_ + body_length_)
      return Status::incomplete;
    request_.body  = buffer_.substr(body_start_, body_length_);
    return status_ = Status::complete;
  }


  HttpServer::HttpServer(HttpLimits limits)
      : limits_(limits)
  {
  }

  HttpServer::~HttpServer()
  {
    for (const Connection &connection : connections_)
      close(connection.socket);
    if (listener_ >= 0)
      close(listener_);
  }

  unsigned
  HttpServer::bind(const std::string &host, const unsigned port)
  {
    addrinfo hints{};
    hints.ai_family   = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags    = AI_PASSIVE | AI_NUMERICSERV;
    addrinfo *found   = nullptr;
    if (getaddrinfo(
          host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0)
      return 0;
    for (addrinfo *address = found; address && listener_ < 0;
         address           = address->ai_next)
      {
                  const int socket_fd = socket(address->ai_family,
                                     address->ai_socktype | SOCK_CLOEXEC,
                                     address->ai_protocol);
                  if (socket_fd < 0)
          continue;
        // SO_REUSEADDR only: with SO_REUSEPORT a second replay on the same
                  // port would share it silently.
                  const int yes = 1;
                  setsockopt(socket_fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
                  if (::bind(socket_fd, address->ai_addr, address->ai_addrlen) == 0 &&
            listen(socket_fd, 64) == 0)
          listener_ = socket_fd;
        else
          close(socket_fd);
      }
    freeaddrinfo(found);
    if (listener_ < 0)
      return 0;
    set_non_blocking(listener_);
    sockaddr_storage bound{};
    socklen_t        size = sizeof bound;
    getsockname(listener_, reinterpret_cast<sockaddr *>(&bound), &size);
    return bound.ss_family == AF_INET6
             ? ntohs(reinterpret_cast<sockaddr_in6 *>(&bound)->sin6_port)
             : ntohs(reinterpret_cast<sockaddr_in *>(&bound)->sin_port);
  }

  void
  HttpServer::serve(const Handler &handler, const int stop_fd)
  {
    for (;;)
      {
        // A listener of -1 is left out by poll.
        const bool          listening = Clock::now() >= listener_paused_until_;
        std::vector<pollfd> watched{{stop_fd, POLLIN, 0},
                                    {listening ? listener_ : -1, POLLIN, 0}};
        for (const Connection &connection : connections_)
          watched.push_back(
            {connection.socket,
             static_cast<short>(connection.answer.empty() ? POLLIN : POLLOUT),
             0});
        // Wake at least every 100 ms to enforce the deadlines.
        poll(watched.data(), watched.size(), 100);
        if (watched[0].revents != 0)
          return;
        if (watched[1].revents & POLLIN)
          accept_connections();

        const Clock::time_point now = Clock::now();
        std::vector<Connection> kept;
        for (std::size_t i = 0; i < connections_.size(); ++i)
          {
            Connection &connection = connections_[i];
            const short events =
              i + 2 < watched.size() && watched[i + 2].fd == connection.socket
                ? watched[i + 2].revents
                : 0;
            bool open = true;
            if (events & (POLLIN | POLLHUP | POLLERR))
              open = connection.answer.empty() ? read_from(connection, handler)
                                               : write_to(connection, handler);
            else if (events & POLLOUT)
              open = write_to(connection, handler);
            open = open && !expired(connection, now);
            if (open)
              kept.push_back(std::move(connection));
            else
              close(connection.socket);
          }
        connections_ = std::move(kept);
      }
  }

  void
  HttpServer::accept_connections()
  {
    for (;;)
      {
        const int socket_fd =
          accept4(listener_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (socket_fd < 0)
          {
            // Out of descriptors: the listener stays readable, so it is
            // left alone a while rather than polled in a busy loop.
            if (errno == EMFILE || errno == ENFILE)
              listener_paused_until_ =
                Clock::now() + std::chrono::milliseconds(100);
            return; // EAGAIN: no more; other errors: the client is gone
          }
        if (connections_.size() >= limits_.max_connections)
          {
            // A fresh socket's send buffer takes this short answer at once.
            const std::string answer = serialized(
              HttpResponse::refusal(503,
                                    "too many connections (" +
                                      std::to_string(limits_.max_connections) +
                                      " open); try again"),
              true);
            [[maybe_unused]] const ssize_t sent =
              send(socket_fd, answer.data(), answer.size(), MSG_NOSIGNAL);
            close(socket_fd);
            continue;
          }
        const Clock::time_point now = Clock::now();
        connections_.push_back(Connection{socket_fd,
                                          HttpRequestReader(limits_),
                                          "",
                                          0,
                                          false,
                                          false,
                                          now,
                                          now,
                                          now});
      }
  }

  bool
  HttpServer::read_from(Connection &connection, const Handler &handler)
  {
    char          chunk[16 * 1024];
    const ssize_t n = recv(connection.socket, chunk, sizeof chunk, 0);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR))
      return false; // closed by the client, or broken
    if (n < 0 || connection.draining)
      return true;
    const Clock::time_point now = Clock::now();
    if (!connection.reader.started())
      connection.request_start = now;
    connection.last_byte = now;
    connection.reader.add(std::string_view(chunk, n));
    return answer(connection, handler);
  }

  bool
  HttpServer::answer(Connection &connection, const Handler &handler)
  {
    switch (connection.reader.status())
      {
        case HttpRequestReader::Status::incomplete:
          return true;
        case HttpRequestReader::Status::refused:
          queue_answer(connection, connection.reader.refusal());
          return write_to(connection, handler);
        case HttpRequestReader::Status::complete:
          break;
      }
    const HttpRequest &request = connection.reader.request();
    HttpResponse       response;
    try
      {
        response = handler(request);
      }
    catch (const std::exception &error)
      {
        response = HttpResponse::refusal(500, error.what());
      }
    const std::string connection_header = request.header("connection");
    response.close =
      response.close || connection_header == "close" ||
      (request.version == "HTTP/1.0" && connection_header != "keep-alive");
    queue_answer(connection, response);
    // A request sent right behind this one (pipelining) is answered next.
    connection.reader.next();
    connection.request_start = Clock::now();
    return write_to(connection, handler);
  }

  void
  HttpServer::queue_answer(Connection &connection, const HttpResponse &response)
  {
    connection.answer      = serialized(response, response.close);
    connection.written     = 0;
    connection.close_after = response.close;
    connection.write_start = Clock::now();
  }

  bool
  HttpServer::write_to(Connection &connection, const Handler &handler)
  {
    while (connection.written < connection.answer.size())
      {
        const ssize_t n = send(connection.socket,
                               connection.answer.data() + connection.written,
                               connection.answer.size() - connection.written,
                               MSG_NOSIGNAL);
        if (n < 0)
          return errno == EAGAIN || errno == EINTR;
        if (n == 0)
          return true; // nothing taken: wait for POLLOUT
        connection.written += n;
      }
    connection.answer.clear();
    connection.written   = 0;
    connection.last_byte = Clock::now();
    if (connection.close_after)
      {
        shutdown(connection.socket, SHUT_WR);
        connection.draining = true;
        return true;
      }
    return answer(connection, handler);
  }

  bool
  HttpServer::expired(Connection &connection, const Clock::time_point now)
  {
    if (connection.draining) // a second for the client to close
      return now - connection.last_byte > std::chrono::seconds(1);
    if (!connection.answer.empty())
      return now - connection.write_start > limits_.write_timeout;
    if (!connection.reader.started())
      return now - connection.last_byte > limits_.idle_timeout;
    if (now - connection.request_start <= limits_.request_timeout &&
        now - connection.last_byte <= limits_.idle_timeout)
      return false;
    // Say why, then close after the drain (a second at most) whatever the
    // client does, so that the answer is not lost to a reset.
    queue_answer(connection,
                 HttpResponse::refusal(
                   408,
                   "the request came too slowly (it must come whole within " +
                     std::to_string(limits_.request_timeout.count() / 1000) +
                     " s, with no pause over " +
                     std::to_string(limits_.idle_timeout.count() / 1000) +
                     " s)"));
    return false;
  }
} // namespace app
