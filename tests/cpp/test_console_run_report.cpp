// The run report: its sources (a replayed simulation, a control log) and its HTML.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scenario_fixtures.hpp"
#include "terraclean/behavior/run_json.hpp"
#include "terraclean/sim_loop/simulate.hpp"
#include "terraclean/console/report_sources.hpp"
#include "terraclean/console/run_report.hpp"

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

TEST(RunReport, ReadsAControlLog) {
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "control-log.jsonl";
  {
    std::ofstream log(path);
    log << R"({"type":"start","time":0,"mono":1,"scenario":"ring","camera":"c","robot":"udp://x:1","rate":30})" << '\n';
    for (int i = 0; i < 30; ++i) {
      const bool out = i >= 20;
      log << R"({"type":"frame","time":)" << i / 30.0 << R"(,"mono":1,"index":)" << i
          << R"(,"frame_time":0,"detections":{"format":"terraclean-detections","version":1,)"
          << R"("territory":{"circle":{"center":[0,0],"radius":0.5}},"objects":[{"id":"t1","position":[)"
          << (out ? 0.6 : 0.2) << R"(,0],"radius":0.035,"inside":)" << (out ? "false" : "true")
          << R"(}],"robot":{"pose":[0,0,0],"stale":false,"age":0},"robot_lost":false}})" << '\n';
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
