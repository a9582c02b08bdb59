#pragma once
#include <string_view>

namespace erythro {

// The report page's script (web/dist/erythro-report.js: Chart.js + three.js + web/src/report.js,
// bundled by esbuild) and style (web/src/report.css), assembled into the library at build time.
std::string_view report_script();
std::string_view report_style();

}  // namespace erythro
