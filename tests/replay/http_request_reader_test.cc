// The replay server's request reader (app/replay/http_server.h): requests
// arriving in pieces, pipelined, and each kind of refusal.
#include "app/replay/http_server.h"

#include <gtest/gtest.h>

#include <string>

using app::HttpLimits;
using app::HttpRequestReader;
using Status = HttpRequestReader::Status;

TEST(HttpRequestReader, ReadsARequestThatComesOneByteAtATime)
{
  const std::string request =
    "POST /frame?x=1 HTTP/1.1\r\nHost: 127.0.0.1:80\r\n"
    "Content-Type: application/json\r\n"
    "content-length: 4\r\n\r\n{\"a\"";
  HttpRequestReader reader{HttpLimits{}};
  EXPECT_FALSE(reader.started());
  for (std::size_t i = 0; i + 1 < request.size(); ++i)
    ASSERT_EQ(reader.add(request.substr(i, 1)), Status::incomplete) << i;
  ASSERT_EQ(reader.add(request.substr(request.size() - 1)), Status::complete);
  EXPECT_EQ(reader.request().method, "POST");
  EXPECT_EQ(reader.request().path, "/frame");
  EXPECT_EQ(reader.request().header("host"), "127.0.0.1:80");
  EXPECT_EQ(reader.request().header("content-length"), "4");
  EXPECT_EQ(reader.request().body, "{\"a\"");
}

TEST(HttpRequestReader, ReadsPipelinedRequestsOneAfterTheOther)
{
  HttpRequestReader reader{HttpLimits{}};
  ASSERT_EQ(reader.add("GET / HTTP/1.1\n\nGET /state HTTP/1.1\r\n\r\nGET"),
            Status::complete);
  EXPECT_EQ(reader.request().path, "/");
  reader.next();
  ASSERT_EQ(reader.status(), Status::complete);
  EXPECT_EQ(reader.request().path, "/state");
  reader.next();
  EXPECT_EQ(reader.status(), Status::incomplete);
  EXPECT_TRUE(reader.started());
}

TEST(HttpRequestReader, RefusesWhatItCannotRead)
{
  HttpLimits limits;
  limits.max_header_bytes = 64;
  limits.max_body_bytes   = 8;
  const auto refusal      = [&](const std::string &bytes) {
    HttpRequestReader reader{limits};
    return reader.add(bytes) == Status::refused ? reader.refusal().status : 0;
  };
  EXPECT_EQ(refusal("GET /\r\n\r\n"), 400);
  EXPECT_EQ(refusal("GET / HTTP/1.1 x\r\n\r\n"), 400);
  EXPECT_EQ(refusal("GET nothing HTTP/1.1\r\n\r\n"), 400);
  EXPECT_EQ(refusal("GET / HTTP/2\r\n\r\n"), 400);
  EXPECT_EQ(refusal("GET / HTTP/1.1\r\nno colon\r\n\r\n"), 400);
  EXPECT_EQ(refusal("GET / HTTP/1.1\r\nBad Name: x\r\n\r\n"), 400);
  EXPECT_EQ(refusal("POST / HTTP/1.1\r\nContent-Length: -1\r\n\r\n"), 400);
  EXPECT_EQ(refusal(
              "POST / HTTP/1.1\r\nContent-Length: 99999999999999999\r\n\r\n"),
            400);
  EXPECT_EQ(refusal("POST / HTTP/1.1\r\nContent-Length: 9\r\n\r\n"), 413);
  EXPECT_EQ(refusal("POST / HTTP/1.1\r\nContent-Length:\r\n\r\n"), 400);
  EXPECT_EQ(refusal("POST / HTTP/1.1\r\nContent-Length: 1\r\n"
                    "Content-Length: 2\r\n\r\nab"),
            400);
  EXPECT_EQ(refusal("POST / HTTP/1.1\r\nTransfer-Encoding:\r\n\r\n"), 501);
  EXPECT_EQ(refusal("POST / HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\n"),
            501);
  // Headers over the limit are refused before they end.
  EXPECT_EQ(refusal("GET / HTTP/1.1\r\nX: " + std::string(100, 'x')), 431);
  HttpRequestReader reader{limits};
  reader.add("GET /\r\n\r\n");
  EXPECT_TRUE(reader.refusal().close);
  EXPECT_EQ(reader.refusal().body, "replay: bad request line\n");
}
