// The report's data and its HTML file.

#include "terraclean/console/run_report.hpp"

#include <cmath>
#include <stdexcept>

#include "terraclean/console/snapshot_json.hpp"
#include "terraclean/console/web_assets.hpp"
#include "terraclean/planning/plan_json.hpp"

namespace terraclean::console {

namespace {

/// Rounds to 0.1 mm or 0.1 mrad: far below what the picture shows, and it keeps the file small.
double fine(double value) { return std::round(value * 1e4) / 1e4; }

/// `text` safe inside a <script> element: no "</" can end it early.
std::string script_safe(const std::string& text) {
  std::string safe;
  safe.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      safe += "<\\/";
      ++i;
    } else {
      safe += text[i];
    }
  }
  return safe;
}

void replace_once(std::string& text, const std::string& marker, std::string_view value) {
  const std::size_t at = text.find(marker);
  if (at == std::string::npos) {
    throw std::logic_error("report template has no " + marker);
  }
  text.replace(at, marker.size(), value);
}

}  // namespace

nlohmann::ordered_json report_to_json(const RunReport& report) {
  nlohmann::ordered_json pushes = nlohmann::ordered_json::array();
  nlohmann::ordered_json samples = nlohmann::ordered_json::array();
  const planning::Push* last_push = nullptr;
  for (const Snapshot& sample : report.samples) {
    // Each push once; samples name it by its index.
    if (sample.push && (last_push == nullptr || !planning::same_push(*last_push, *sample.push))) {
      nlohmann::ordered_json push = planning::push_to_json(*sample.push);
      push["time"] = fine(sample.run_time);
      pushes.push_back(std::move(push));
      last_push = &*sample.push;
    }
    nlohmann::ordered_json objects = nlohmann::ordered_json::array();
    for (const ObjectMark& object : sample.objects) {
      objects.push_back({object.id, fine(object.position.x()), fine(object.position.y()), fine(object.radius),
                         to_string(object.state)});
    }
    samples.push_back({{"t", fine(sample.run_time)},
                       {"robot", {fine(sample.robot.position.x()), fine(sample.robot.position.y()),
                                  fine(sample.robot.heading)}},
                       {"lost", sample.robot_lost},
                       {"objects", std::move(objects)},
                       {"push", sample.push ? static_cast<int>(pushes.size()) - 1 : -1},
                       {"state", sample.state},
                       {"reason", sample.reason},
                       {"counts", {sample.objects_left, sample.pushes_attempted, sample.pushes_succeeded,
                                   sample.replans}}});
  }
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const ConsoleEvent& event : report.events) {
    events.push_back({{"t", fine(event.elapsed)}, {"kind", event.kind}, {"text", event.text}});
  }
  return {{"format", "terraclean-report"}, {"version", 1},          {"title", report.title},
          {"source", report.source},       {"scenario", report.scenario}, {"summary", report.summary},
          {"pushes", std::move(pushes)},   {"samples", std::move(samples)}, {"events", std::move(events)}};
}

std::string report_html(const RunReport& report) {
  std::string title;
  for (const char c : report.title) {
    if (c == '<') title += "&lt;";
    else if (c == '>') title += "&gt;";
    else if (c == '&') title += "&amp;";
    else title += c;
  }
  // The run's own text goes in last, so that nothing in it is taken for a marker.
  std::string page(report_page());
  replace_once(page, "TERRACLEAN_TITLE", title);
  replace_once(page, "/*TERRACLEAN_STYLE*/", style_sheet());
  replace_once(page, "/*TERRACLEAN_MAP_JS*/", map_script());
  replace_once(page, "/*TERRACLEAN_REPORT_JS*/", report_script());
  replace_once(page, "/*TERRACLEAN_REPORT_DATA*/", script_safe(report_to_json(report).dump()));
  return page;
}

}  // namespace terraclean::console
