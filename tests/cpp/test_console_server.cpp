// The console server over real loopback sockets: the page, the event
// stream, frames, control actions with and without the token, and bad
// requests, after which it goes on serving.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "http_client.hpp"
#include "terraclean/console/console_server.hpp"
#include "terraclean/console/web_assets.hpp"
#include "terraclean/link/link.hpp"
#include "terraclean/vision/camera.hpp"

namespace terraclean::console {
namespace {

using testing::HttpConnection;
using testing::http_exchange;
using testing::http_status;

nlohmann::ordered_json scene() {
  return {{"format", "terraclean-scenario"}, {"version", 1}, {"name", "console-test"},
          {"territory", {{"circle", {{"center", {0, 0}}, {"radius", 0.5}}}}}};
}

Snapshot snapshot_with(std::size_t objects_left) {
  Snapshot snapshot;
  snapshot.elapsed = 1.5;
  snapshot.state = "approach";
  snapshot.objects_left = objects_left;
  snapshot.objects.push_back({"can1", {0.1, 0.2}, 0.035, ObjectState::seen});
  snapshot.objects.push_back({"can2", {-0.1, 0.0}, 0.035, ObjectState::unseen});
  return snapshot;
}

/// The JSON of the first SSE message of `type` in `stream`, or null.
nlohmann::json first_message(const std::string& stream, const std::string& type) {
  std::size_t at = 0;
  while ((at = stream.find("data: ", at)) != std::string::npos) {
    const std::size_t end = stream.find("\n\n", at);
    if (end == std::string::npos) break;
    const nlohmann::json message = nlohmann::json::parse(stream.substr(at + 6, end - at - 6));
    if (message["type"] == type) return message;
    at = end;
  }
  return nullptr;
}

std::string body_of(const std::string& answer) {
  const std::size_t at = answer.find("\r\n\r\n");
  return at == std::string::npos ? "" : answer.substr(at + 4);
}

TEST(ConsoleServer, ServesThePageAndItsScripts) {
  ConsoleServer server({}, scene());
  const std::string page = http_exchange(server.port(), "GET / HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(http_status(page), 200) << page;
  EXPECT_NE(page.find("Content-Type: text/html"), std::string::npos);
  EXPECT_NE(page.find("<title>terraclean console</title>"), std::string::npos);
  EXPECT_EQ(body_of(page), std::string(web_asset("/")->content));
  for (const char* path : {"/console.js", "/map.js", "/console.css"}) {
    const std::string answer = http_exchange(server.port(), std::string("GET ") + path + " HTTP/1.1\r\n\r\n");
    EXPECT_EQ(http_status(answer), 200) << path;
    EXPECT_EQ(body_of(answer), std::string(web_asset(path)->content)) << path;
  }
  EXPECT_EQ(server.url(), server.view_url() + "?token=" + server.token());
  EXPECT_EQ(server.view_url(), "http://127.0.0.1:" + std::to_string(server.port()) + "/");
}

TEST(ConsoleServer, StreamDeliversTheSceneThenASnapshotThenEvents) {
  ConsoleServer server({}, scene());
  HttpConnection stream(server.port());
  stream.send("GET /events HTTP/1.1\r\nAccept: text/event-stream\r\n\r\n");
  std::string received = stream.read("\"type\":\"scene\"");
  EXPECT_NE(received.find("Content-Type: text/event-stream"), std::string::npos) << received;
  EXPECT_EQ(first_message(received, "scene")["scenario"]["name"], "console-test");

  server.publish(snapshot_with(2));
  received = stream.read("\"type\":\"status\"");
  const nlohmann::json status = first_message(received, "status");
  ASSERT_FALSE(status.is_null()) << received;
  EXPECT_EQ(status["counts"]["objects_left"], 2);
  EXPECT_EQ(status["state"], "approach");
  EXPECT_EQ(status["objects"][1]["state"], "unseen");
  EXPECT_EQ(status["mode"], "running");
  EXPECT_TRUE(status["link"].is_null());

  server.post_events({{2.0, "push_started", "out push of can1"}});
  received = stream.read("push_started");
  const nlohmann::json event = first_message(received, "event");
  ASSERT_FALSE(event.is_null()) << received;
  EXPECT_EQ(event["text"], "out push of can1");
  EXPECT_EQ(server.stats().streams_now, 1u);
}

TEST(ConsoleServer, ControlActionsNeedTheToken) {
  ConsoleServer server({}, scene());
  const std::uint16_t port = server.port();
  EXPECT_EQ(http_status(http_exchange(port, "POST /api/stop HTTP/1.1\r\n\r\n")), 403);
  EXPECT_EQ(http_status(http_exchange(port, "POST /api/stop?token=0123 HTTP/1.1\r\n\r\n")), 403);
  EXPECT_EQ(http_status(http_exchange(port, "POST /api/pause?token= HTTP/1.1\r\n\r\n")), 403);
  EXPECT_FALSE(server.take_command().has_value()) << "a refused request reached the loop";

  const std::string answer =
      http_exchange(port, "POST /api/stop?token=" + server.token() + " HTTP/1.1\r\n\r\n");
  EXPECT_EQ(http_status(answer), 202) << answer;
  std::optional<OperatorCommand> command = server.take_command();
  ASSERT_TRUE(command.has_value());
  EXPECT_EQ(command->action, OperatorAction::stop);
  EXPECT_EQ(command->client.rfind("127.0.0.1:", 0), 0u) << command->client;
  EXPECT_NE(body_of(answer).find(command->client), std::string::npos);

  // The token may come in a header too.
  EXPECT_EQ(http_status(http_exchange(port, "POST /api/pause HTTP/1.1\r\nX-Console-Token: " + server.token() +
                                                "\r\n\r\n")),
            202);
  command = server.take_command();
  ASSERT_TRUE(command.has_value());
  EXPECT_EQ(command->action, OperatorAction::pause);
  EXPECT_FALSE(server.take_command().has_value());
}

TEST(ConsoleServer, BadRequestsGet4xxAndTheServerGoesOn) {
  ConsoleServer server({}, scene());
  const std::uint16_t port = server.port();
  EXPECT_EQ(http_status(http_exchange(port, "GARBAGE\r\n\r\n")), 400);
  EXPECT_EQ(http_status(http_exchange(port, "GET / HTTP/7.0\r\n\r\n")), 400);
  EXPECT_EQ(http_status(http_exchange(port, "GET /%zz HTTP/1.1\r\n\r\n")), 400);
  EXPECT_EQ(http_status(http_exchange(port, "GET /nothing-here HTTP/1.1\r\n\r\n")), 404);
  EXPECT_EQ(http_status(http_exchange(port, "POST /api/launch?token=" + server.token() + " HTTP/1.1\r\n\r\n")), 404);
  EXPECT_EQ(http_status(http_exchange(port, "GET /api/stop?token=" + server.token() + " HTTP/1.1\r\n\r\n")), 405);
  EXPECT_EQ(http_status(http_exchange(port, "DELETE / HTTP/1.1\r\n\r\n")), 405);
  EXPECT_EQ(http_status(http_exchange(port, "GET /" + std::string(9000, 'a'))), 431);
  EXPECT_EQ(http_status(http_exchange(port, "GET /frame.jpg HTTP/1.1\r\n\r\n")), 503);  // no frame yet
  EXPECT_EQ(http_status(http_exchange(port, "GET /api/state HTTP/1.1\r\n\r\n")), 503);  // no status yet
  {
    HttpConnection silent(port);  // connects and says nothing: times out without holding anyone up
    HttpConnection half(port);
    half.send("GET / HT");
  }
  EXPECT_FALSE(server.take_command().has_value());
  EXPECT_EQ(http_status(http_exchange(port, "GET / HTTP/1.1\r\n\r\n")), 200);
  server.publish(snapshot_with(3));
  const std::string state = http_exchange(port, "GET /api/state HTTP/1.1\r\n\r\n");
  EXPECT_EQ(http_status(state), 200);
  EXPECT_EQ(nlohmann::json::parse(body_of(state))["counts"]["objects_left"], 3);
  EXPECT_GE(server.stats().refused, 10u);
}

TEST(ConsoleServer, ServesTheNewestFrameWithOverlaysAsJpeg) {
  const vision::PinholeCamera camera = vision::PinholeCamera::overhead(vision::OverheadView{});
  ConsoleServer server({}, scene(), vision::Calibration::of(camera));
  EXPECT_FALSE(server.wants_frame()) << "nobody watches yet";
  HttpConnection stream(server.port());
  stream.send("GET /events HTTP/1.1\r\n\r\n");
  stream.read("\"type\":\"scene\"");
  for (int i = 0; i < 100 && !server.wants_frame(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(server.wants_frame());

  CameraFrame frame;
  const vision::ImageSize size = vision::OverheadView{}.image;
  frame.image = cv::Mat(size.height, size.width, CV_8UC3, cv::Scalar(200, 200, 200));
  frame.index = 7;
  frame.captured = Clock::now();
  planning::Push push;
  push.object = "can1";
  push.start = {-0.2, 0.0};
  push.corridor_length = 0.4;
  push.corridor_width = 0.22;
  push.path = {{-0.3, -0.1}, {-0.2, 0.0}};
  push.object_final = {0.5, 0.0};
  frame.push = PushOverlay{push, {0.1, 0.0}, 0.11};
  server.publish_frame(frame);
  EXPECT_FALSE(server.wants_frame()) << "a frame was just taken";

  const std::string answer = http_exchange(server.port(), "GET /frame.jpg?index=7 HTTP/1.1\r\n\r\n");
  ASSERT_EQ(http_status(answer), 200) << answer.substr(0, 200);
  EXPECT_NE(answer.find("X-Frame-Index: 7"), std::string::npos);
  const std::string jpeg = body_of(answer);
  const cv::Mat decoded = cv::imdecode(std::vector<std::uint8_t>(jpeg.begin(), jpeg.end()), cv::IMREAD_COLOR);
  const int width = ConsoleConfig{}.frame_width;  // wider frames are scaled down to it
  ASSERT_LT(width, size.width);
  ASSERT_EQ(decoded.cols, width);
  ASSERT_EQ(decoded.rows, size.height * width / size.width);
  // The corridor is drawn: some pixels are no longer the plain grey.
  cv::Mat difference;
  cv::absdiff(decoded, cv::Scalar(200, 200, 200), difference);
  cv::Mat channels;
  cv::cvtColor(difference, channels, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(channels > 40), 200);

  server.publish(snapshot_with(1));
  const std::string received = stream.read("\"index\":7");
  const nlohmann::json status = first_message(received, "status");
  ASSERT_FALSE(status.is_null()) << received;
  EXPECT_EQ(status["frame"]["index"], 7);
  EXPECT_GE(status["frame"]["age"].get<double>(), 0.0);
}

TEST(ConsoleServer, AClientThatStopsReadingNeverBlocksPublish) {
  ConsoleConfig config;
  config.status_rate = 1000.0;
  ConsoleServer server(config, scene());
  HttpConnection stalled(server.port());  // asks for the stream and never reads it
  stalled.send("GET /events HTTP/1.1\r\n\r\n");
  Snapshot big = snapshot_with(1);
  for (int i = 0; i < 2000; ++i) big.objects.push_back({"o" + std::to_string(i), {0.0, 0.0}, 0.03, ObjectState::seen});
  const auto began = Clock::now();
  double slowest = 0.0;
  for (int i = 0; i < 300; ++i) {
    const auto before = Clock::now();
    server.publish(big);
    slowest = std::max(slowest, std::chrono::duration<double>(Clock::now() - before).count());
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const double total = std::chrono::duration<double>(Clock::now() - began).count();
  EXPECT_LT(slowest, 0.02) << "a publish waited for the stalled client";
  EXPECT_LT(total, 3.0);
  EXPECT_EQ(http_status(http_exchange(server.port(), "GET / HTTP/1.1\r\n\r\n")), 200);
}

TEST(ConsoleServer, RefusesABadConfigAndAnAddressInUse) {
  ConsoleConfig bad;
  bad.jpeg_quality = 0;
  EXPECT_THROW(ConsoleServer(bad, scene()), std::invalid_argument);
  bad = {};
  bad.status_rate = 0.0;
  EXPECT_THROW(ConsoleServer(bad, scene()), std::invalid_argument);
  bad = {};
  bad.niceness = 20;
  EXPECT_THROW(ConsoleServer(bad, scene()), std::invalid_argument);
  bad = {};
  bad.frame_width = 8;
  EXPECT_THROW(ConsoleServer(bad, scene()), std::invalid_argument);
  ConsoleServer first({}, scene());
  ConsoleConfig same;
  same.port = first.port();
  EXPECT_THROW(ConsoleServer(same, scene()), link::LinkError);
}

}  // namespace
}  // namespace terraclean::console
