// Feeds bytes to the replay server's request reader (app/replay/
// http_server.h) as a client's socket would send them: in pieces whose
// sizes come from the input itself, then pipelined requests one after the
// other. Whatever comes, the reader either waits, refuses with a status it
// documents, or hands over a request whose body has its Content-Length.
// Seeds: the requests the page and the tests send, written here.
#include "app/replay/http_server.h"
#include "tests/fuzz/fuzz_support.h"

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string_view>

namespace fs = std::filesystem;

extern "C" int
LLVMFuzzerInitialize(int *, char ***)
{
  if (const fs::path seeds = fuzz_support::seed_folder(); !seeds.empty())
    {
      std::ofstream(seeds / "get_page.http", std::ios::binary)
        << "GET / HTTP/1.1\r\nHost: 127.0.0.1:8080\r\n\r\n";
      std::ofstream(seeds / "post_frame.http", std::ios::binary)
        << "POST /frame HTTP/1.1\r\nHost: localhost\r\n"
           "Content-Type: application/json\r\nContent-Length: 14\r\n\r\n"
           "{\"events\": []}GET /state HTTP/1.0\nConnection: keep-alive\n\n";
      std::exit(0);
    }
  return 0;
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  if (size == 0)
    return 0;
  app::HttpLimits limits;
  limits.max_header_bytes = 512; // small limits: reached by small inputs
  limits.max_body_bytes   = 256;
  app::HttpRequestReader reader(limits);
  // The first byte sets the size of the pieces (1 to 32 bytes).
  const std::size_t      piece = 1 + data[0] % 32;
  const std::string_view bytes(reinterpret_cast<const char *>(data) + 1,
                               size - 1);
  const std::set<int>    documented = {400, 413, 431, 501};
  for (std::size_t at = 0; at < bytes.size(); at += piece)
    {
      reader.add(bytes.substr(at, piece));
      // Every request already whole is answered in turn, as the server does.
      for (int requests = 0; requests < 1000; ++requests)
        {
          if (reader.status() == app::HttpRequestReader::Status::refused)
            {
              if (documented.count(reader.refusal().status) == 0 ||
                  !reader.refusal().close)
                std::abort();
              return 0;
            }
          if (reader.status() != app::HttpRequestReader::Status::complete)
            break;
          const app::HttpRequest &request = reader.request();
          const std::string       length  = request.header("content-length");
          if (request.path.empty() || request.path[0] != '/' ||
              request.body.size() > limits.max_body_bytes ||
              (!length.empty() && std::stoull(length) != request.body.size()))
            std::abort();
          reader.next();
        }
    }
  return 0;
}
