// The run report: its sources (a replayed simulation, a control log) and its HTML.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scenario_fixtures.hpp"
#include "terraclean/behavior/run_json.hpp"
#include "terraclean/sim_loop/simulate.hpp"
#include "terraclean/console/report_sources.hpp"
#include "terraclean/console/run_report.hpp"
#include "terraclean/planning/plan_json.hpp"
#include "terraclean/planning/planner.hpp"

namespace terraclean::console {
namespace {

scenario::Scenario two_cans() {
  return test::make_scenario(geometry::ConvexRegion::circle({0, 0}, 0.5), -0.2, -0.1,
                             {{"can1", 0.25, 0.1}, {"can2", -0.1, 0.3}});
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t found = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++found;
  return found;
}

TEST(RunReport, ReplaysASimulationIntoATimeline) {
  const scenario::Scenario scenario = two_cans();
  const behavior::RunResult run = sim_loop::simulate(scenario);
  ASSERT_EQ(run.outcome, behavior::RunOutcome::cleared);
  const RunReport report = report_of_simulation(behavior::run_to_json(run), "run.json", scenario, 0, 10.0);
  EXPECT_EQ(report.source, "simulate");
  ASSERT_GE(report.samples.size(), static_cast<std::size_t>(run.sim_time * 10.0 * 0.9));
  EXPECT_EQ(report.samples.front().objects_left, 2u);
  EXPECT_EQ(report.samples.back().objects_left, 0u);
  EXPECT_DOUBLE_EQ(report.samples.back().run_time, run.sim_time);
  for (std::size_t i = 1; i < report.samples.size(); ++i) {
    EXPECT_GE(report.samples[i].run_time, report.samples[i - 1].run_time);
  }
  std::size_t finished = 0;
  for (const ConsoleEvent& event : report.events) finished += event.kind == "push_finished" ? 1 : 0;
  EXPECT_EQ(finished, run.pushes_succeeded);
  EXPECT_EQ(report.events.back().kind, "end");
  EXPECT_EQ(report.summary["outcome"], "cleared");

  const nlohmann::ordered_json data = report_to_json(report);
  EXPECT_EQ(data["format"], "terraclean-report");
  EXPECT_EQ(data["pushes"].size(), run.pushes_attempted);  // each push once, however many samples show it
}

TEST(RunReport, RefusesARunTheReplayDoesNotGive) {
  const scenario::Scenario scenario = two_cans();
  nlohmann::ordered_json run = behavior::run_to_json(sim_loop::simulate(scenario));
  run["sim_time"] = run["sim_time"].get<double>() + 1.0;
  try {
    report_of_simulation(run, "run.json", scenario, 0);
    FAIL() << "a run with another sim_time was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("run.json: /sim_time: the replay of test"), std::string::npos)
        << error.what();
  }
  run.erase("policy");
  EXPECT_THROW(report_of_simulation(run, "run.json", scenario, 0), std::invalid_argument);
}

TEST(RunReport, ReplaysARunFromPixelsWithTheConditionsItRecords) {
  const scenario::Scenario scenario = two_cans();
  sim_loop::SimulateOptions options;
  options.seed = 5;
  options.perception = sim_loop::PerceptionKind::vision;
  options.camera.latency = 2;
  options.camera.noise = vision::CameraNoise::scaled(0.5);
  const behavior::RunResult run = sim_loop::simulate(scenario, options);
  ASSERT_EQ(run.outcome, behavior::RunOutcome::cleared);
  const nlohmann::ordered_json file = behavior::run_to_json(run);
  ASSERT_EQ(file["conditions"]["perception"], "vision");
  ASSERT_EQ(file["conditions"]["seed"], 5);

  const RunReport report = report_of_simulation(file, "run.json", scenario);  // no seed: the file's
  EXPECT_EQ(report.summary["perception"], "vision");
  EXPECT_EQ(report.summary["seed"], 5);
  EXPECT_DOUBLE_EQ(report.samples.back().run_time, run.sim_time);
  try {
    report_of_simulation(file, "run.json", scenario, 6);
    FAIL() << "a --seed other than the file's was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("run.json: /conditions/seed: the run was simulated with seed 5, not 6"),
              std::string::npos)
        << error.what();
  }
  // Without its conditions, the file is replayed from ground truth, which ends otherwise.
  nlohmann::ordered_json old = file;
  old.erase("conditions");
  EXPECT_THROW(report_of_simulation(old, "run.json", scenario, 5), std::invalid_argument);
}

/// A control log's start record, of a 30 Hz run on "ring".
constexpr const char* kStartLine =
    R"({"type":"start","time":0,"mono":1,"scenario":"ring","camera":"c","robot":"udp://x:1","rate":30})";

/// Writes control-log frame `index` (at 30 frames a second): the 0.5 m
/// circle and one can `id` at `position` [m], inside while its centre is.
void write_frame(std::ostream& log, int index, const char* id, const geometry::Vec2& position) {
  const bool inside = position.norm() < 0.5;
  log << R"({"type":"frame","time":)" << index / 30.0 << R"(,"mono":1,"index":)" << index
      << R"(,"frame_time":0,"detections":{"format":"terraclean-detections","version":1,)"
      << R"("territory":{"circle":{"center":[0,0],"radius":0.5}},"objects":[{"id":")" << id << R"(","position":[)"
      << position.x() << "," << position.y() << R"(],"radius":0.035,"inside":)" << (inside ? "true" : "false")
      << R"(}],"robot":{"pose":[0,0,0],"stale":false,"age":0},"robot_lost":false}})" << '\n';
}

TEST(RunReport, ReadsAControlLog) {
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "control-log.jsonl";
  {
    std::ofstream log(path);
    log << kStartLine << '\n';
    for (int i = 0; i < 30; ++i) {
      write_frame(log, i, "t1", {i >= 20 ? 0.6 : 0.2, 0.0});
    }
    log << R"({"type":"operator","time":1.0,"mono":2,"action":"stop","client":"127.0.0.1:5"})" << '\n';
    log << R"({"type":"end","time":1.1,"mono":2,"outcome":"stopped_by_operator","reason":"STOP from 127.0.0.1:5",)"
        << R"("stop_acknowledged":true,"loop":{"median_period":0.0333,"p99_period":0.04}})" << '\n';
  }
  const RunReport report = report_of_control_log(path.string(), std::nullopt, 10.0);
  EXPECT_EQ(report.source, "control");
  EXPECT_EQ(report.title, "ring: control");
  EXPECT_EQ(report.scenario["territory"]["circle"]["radius"], 0.5);
  EXPECT_GE(report.samples.size(), 10u);
  EXPECT_LE(report.samples.size(), 12u);  // 1 s of frames at 10 a second, and the end
  EXPECT_EQ(report.samples.front().objects_left, 1u);
  EXPECT_EQ(report.samples.back().objects_left, 0u);
  std::vector<std::string> kinds;
  for (const ConsoleEvent& event : report.events) kinds.push_back(event.kind);
  EXPECT_EQ(kinds, (std::vector<std::string>{"push_finished", "operator", "end"}));
  EXPECT_EQ(report.events[1].text, "stop from 127.0.0.1:5");
  EXPECT_EQ(report.summary["outcome"], "stopped_by_operator");
}

/// A control log of 30 frames over 1 s in which one can goes out at frame
/// 20, with `push_line` before frame 5 and `end_line` before frame 21.
void write_log_with_push(const std::filesystem::path& path, const std::string& push_line, const std::string& end_line) {
  std::ofstream log(path);
  log << kStartLine << '\n';
  for (int i = 0; i < 30; ++i) {
    if (i == 5) log << push_line << '\n';
    if (i == 21) log << end_line << '\n';
    write_frame(log, i, "can1", {i >= 20 ? 0.6 : 0.25, 0.1});
  }
  log << R"({"type":"end","time":1.1,"mono":2,"outcome":"cleared","reason":"","stop_acknowledged":true})" << '\n';
}

TEST(RunReport, ShowsThePushesAControlLogRecords) {
  const planning::Plan plan = planning::Planner().plan_all(two_cans());
  ASSERT_FALSE(plan.pushes.empty());
  const planning::Push& planned = plan.pushes.front();
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "push-log.jsonl";
  const nlohmann::ordered_json push_record = {{"type", "push"}, {"time", 5 / 30.0}, {"mono", 1},
                                              {"push", planning::push_to_json(planned)},
                                              {"pushes", {{"attempted", 0}, {"succeeded", 0}}}};
  const nlohmann::ordered_json end_record = {{"type", "push_end"}, {"time", 21 / 30.0}, {"mono", 1},
                                             {"object", planned.object},
                                             {"pushes", {{"attempted", 1}, {"succeeded", 1}}}};
  write_log_with_push(path, push_record.dump(), end_record.dump());

  const RunReport report = report_of_control_log(path.string(), std::nullopt, 100.0);  // every frame
  std::size_t with_push = 0;
  for (const Snapshot& sample : report.samples) {
    if (sample.run_time >= 5 / 30.0 - 1e-9 && sample.run_time < 21 / 30.0 - 1e-9) {
      ASSERT_TRUE(sample.push.has_value()) << "at " << sample.run_time;
      EXPECT_EQ(sample.push->object, planned.object);
      EXPECT_EQ(sample.push->kind, planned.kind);
      EXPECT_EQ(sample.push->start, planned.start);
      EXPECT_EQ(sample.push->path.size(), planned.path.size());
      EXPECT_EQ(sample.state, "push");
      ++with_push;
    } else if (sample.run_time >= 21 / 30.0) {
      EXPECT_FALSE(sample.push.has_value()) << "at " << sample.run_time;
    }
  }
  EXPECT_EQ(with_push, 16u);  // frames 5 to 20
  EXPECT_EQ(report.samples.back().pushes_succeeded, 1u);
  EXPECT_EQ(report.samples.back().pushes_attempted, 1u);
  std::vector<std::string> kinds;
  for (const ConsoleEvent& event : report.events) kinds.push_back(event.kind);
  EXPECT_EQ(kinds, (std::vector<std::string>{"push_started", "push_finished", "end"}));
  EXPECT_EQ(report.events.front().text, std::string(planning::to_string(planned.kind)) + " push of " + planned.object);
  EXPECT_EQ(report_to_json(report)["pushes"].size(), 1u);  // the push, once

  // A push record that is not a push names its line and field.
  nlohmann::ordered_json bad = push_record;
  bad["push"]["kind"] = "fling";
  write_log_with_push(path, bad.dump(), end_record.dump());
  try {
    report_of_control_log(path.string(), std::nullopt);
    FAIL() << "a push of an unknown kind was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("push-log.jsonl:7: /push"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("/kind"), std::string::npos) << error.what();
  }
}

TEST(RunReport, NamesTheLineOfABadLog) {
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "bad-log.jsonl";
  {
    std::ofstream log(path);
    log << R"({"type":"start","time":0})" << '\n' << R"({"type":"frame","time":0.1,"detections":{}})" << '\n';
  }
  try {
    report_of_control_log(path.string(), std::nullopt);
    FAIL() << "a frame without detections was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("bad-log.jsonl:2: a frame record"), std::string::npos) << error.what();
  }
  EXPECT_THROW(report_of_control_log((std::filesystem::path(::testing::TempDir()) / "none.jsonl").string(), std::nullopt),
               std::invalid_argument);
}

TEST(RunReport, HtmlIsSelfContainedAndItsDataCannotEndItsScript) {
  scenario::Scenario scenario = two_cans();
  scenario.name = "evil</script><script>alert(1)</script>";
  const behavior::RunResult run = sim_loop::simulate(scenario);
  const std::string html = report_html(report_of_simulation(behavior::run_to_json(run), "run.json", scenario, 0));
  EXPECT_EQ(count(html, "</script"), 3u);  // the data's, map.js's and report.js's: nothing in the data closes one
  EXPECT_NE(html.find(R"(evil<\/script>)"), std::string::npos);
  EXPECT_EQ(count(html, "<script src"), 0u);
  EXPECT_EQ(count(html, "<link"), 0u);
  EXPECT_NE(html.find("<title>evil&lt;/script&gt;"), std::string::npos);
  EXPECT_EQ(html.find("TERRACLEAN_"), std::string::npos) << "a template marker was left";
}

}  // namespace
}  // namespace terraclean::console
