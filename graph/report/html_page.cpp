#include "graph/report/html_page.h"

namespace regrasp {

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string html_page(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + html_escape(title) +
         "</title>\n<style>\n"
         "body { font-family: sans-serif; margin: 2em auto; max-width: 1320px; padding: 0 1em; color: #222; }\n"
         "h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 1.6em; }\n"
         "table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.9em; }\n"
         "th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; }\n"
         "th { background: #f2f2f2; } td.number { text-align: right; font-variant-numeric: tabular-nums; }\n"
         ".figures { display: flex; flex-wrap: wrap; gap: 1em; }\n"
         ".figures svg { width: 640px; max-width: 100%; height: auto; border: 1px solid #ddd; }\n"
         "p.note { color: #555; max-width: 60em; }\n"
         "</style>\n</head>\n<body>\n<h1>" + html_escape(title) + "</h1>\n" + body + "</body>\n</html>\n";
}

}  // namespace regrasp
