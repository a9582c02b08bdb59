// The report's script and style, included byte for byte by the assembler (.incbin) from the paths
// CMake passes (ERYTHRO_REPORT_JS_PATH, ERYTHRO_REPORT_CSS_PATH); CMake lists them as this file's
// dependencies, so a rebuilt bundle rebuilds the library.
#include "erythro/report/report_assets.hpp"

#ifndef ERYTHRO_REPORT_JS_PATH
#error "ERYTHRO_REPORT_JS_PATH must name web/dist/erythro-report.js (set by CMakeLists.txt)"
#endif

// NOLINTNEXTLINE
__asm__(".pushsection .rodata\n"
        ".balign 16\n"
        ".global erythro_report_js_begin\n"
        "erythro_report_js_begin:\n"
        ".incbin \"" ERYTHRO_REPORT_JS_PATH "\"\n"
        ".global erythro_report_js_end\n"
        "erythro_report_js_end:\n"
        ".balign 16\n"
        ".global erythro_report_css_begin\n"
        "erythro_report_css_begin:\n"
        ".incbin \"" ERYTHRO_REPORT_CSS_PATH "\"\n"
        ".global erythro_report_css_end\n"
        "erythro_report_css_end:\n"
        ".popsection\n");

extern "C" const char erythro_report_js_begin[], erythro_report_js_end[];
extern "C" const char erythro_report_css_begin[], erythro_report_css_end[];

namespace erythro {

std::string_view report_script() {
  return {erythro_report_js_begin, static_cast<std::size_t>(erythro_report_js_end - erythro_report_js_begin)};
}

std::string_view report_style() {
  return {erythro_report_css_begin, static_cast<std::size_t>(erythro_report_css_end - erythro_report_css_begin)};
}

}  // namespace erythro
