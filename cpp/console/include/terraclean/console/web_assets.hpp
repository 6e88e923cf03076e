#pragma once
/// The console's page and the report's pieces, plain HTML, CSS and JS from
/// cpp/console/web/, compiled into the program so that they work offline.

#include <optional>
#include <string_view>

namespace terraclean::console {

struct WebAsset {
  std::string_view content;
  std::string_view content_type;  ///< "text/html; charset=utf-8", ...
};

/// The asset served at `path` ("/", "/console.css", "/map.js", "/console.js"), if any.
std::optional<WebAsset> web_asset(std::string_view path);

/// The files themselves, for the self-contained report.
std::string_view map_script();     ///< map.js: draws a territory, objects, the robot and a push on a canvas.
std::string_view report_script();  ///< report.js: the report's timeline.
std::string_view report_page();    ///< report.html: the template the report fills in.
std::string_view style_sheet();    ///< console.css, shared by the console and the report.

}  // namespace terraclean::console
