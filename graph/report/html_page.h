// The pieces of the reports' HTML pages: text escaping and a plain, script-free page with a small style sheet
// (tables right-aligned for numbers, SVG figures scaled to the page width).
#pragma once

#include <string>

namespace regrasp {

// The text with &, <, >, " and ' replaced by entities (safe in element content and in attribute values).
std::string html_escape(const std::string& text);

// A complete HTML5 document: `title` (escaped) in <title> and <h1>, then `body` (HTML, not escaped).
std::string html_page(const std::string& title, const std::string& body);

}  // namespace regrasp
