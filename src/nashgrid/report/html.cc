#include "nashgrid/report/html.h"

#include <algorithm>

#include "nashgrid/viewer/scene.h"

namespace nashgrid {

std::string html_escape(const std::string& text) { return xml_escape(text); }

namespace {
const char* kStyle = R"css(
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; max-width: 1100px; margin: 2em auto;
       padding: 0 1em; color: #1b1b1b; line-height: 1.45; }
h1 { font-size: 1.7em; margin-bottom: 0.2em; }
h2 { border-bottom: 2px solid #3a6ea5; padding-bottom: 0.15em; margin-top: 2.2em; }
h3 { margin-top: 1.4em; }
table { border-collapse: collapse; margin: 0.8em 0 1.2em 0; font-variant-numeric: tabular-nums; }
caption { caption-side: top; text-align: left; font-weight: bold; padding-bottom: 0.3em; }
th, td { border: 1px solid #b9c3cf; padding: 0.25em 0.6em; text-align: center; }
th { background: #eef2f7; }
td.marked { background: #ffe3c2; font-weight: bold; }
td.eq { background: #d8f0d8; }
figure { margin: 1em 0; }
figure svg { max-width: 100%; height: auto; border: 1px solid #e0e0e0; }
figcaption { font-size: 0.92em; color: #444; }
pre { background: #f6f8fa; padding: 0.8em; overflow-x: auto; font-size: 0.88em; }
nav ol { columns: 2; }
.note { color: #555; font-size: 0.92em; }
)css";
}  // namespace

HtmlReport::HtmlReport(std::string title) : title_(std::move(title)) {}

void HtmlReport::close_section() {
  if (in_section_) body_ += "</section>\n";
  in_section_ = false;
}

void HtmlReport::begin_section(const std::string& id, const std::string& heading) {
  close_section();
  toc_.emplace_back(id, heading);
  body_ += "<section id=\"" + html_escape(id) + "\">\n<h2>" + std::to_string(toc_.size()) + ". " +
           html_escape(heading) + "</h2>\n";
  in_section_ = true;
}

void HtmlReport::subheading(const std::string& text) { body_ += "<h3>" + html_escape(text) + "</h3>\n"; }

void HtmlReport::paragraph(const std::string& text) { body_ += "<p>" + html_escape(text) + "</p>\n"; }

void HtmlReport::raw(const std::string& html) { body_ += html; }

void HtmlReport::preformatted(const std::string& text) { body_ += "<pre>" + html_escape(text) + "</pre>\n"; }

void HtmlReport::table(const HtmlTable& t) {
  // data-shape (rows x columns as drawn) lets the browser test check the rendered shape.
  std::size_t cols = t.header.size();
  for (const auto& row : t.rows) cols = std::max(cols, row.size());
  std::size_t rows = t.rows.size() + (t.header.empty() ? 0 : 1);
  body_ += "<table data-shape=\"" + std::to_string(rows) + "x" + std::to_string(cols) + "\"";
  if (!t.id.empty()) body_ += " id=\"" + html_escape(t.id) + "\"";
  if (!t.css_class.empty()) body_ += " class=\"" + html_escape(t.css_class) + "\"";
  body_ += ">\n";
  if (!t.caption.empty()) body_ += "<caption>" + html_escape(t.caption) + "</caption>\n";
  if (!t.header.empty()) {
    body_ += "<thead><tr>";
    for (const auto& h : t.header) body_ += "<th>" + html_escape(h) + "</th>";
    body_ += "</tr></thead>\n";
  }
  body_ += "<tbody>\n";
  for (const auto& row : t.rows) {
    body_ += "<tr>";
    for (const auto& c : row) {
      std::string tag = c.header ? "th" : "td";
      body_ += "<" + tag;
      if (c.marked) body_ += " class=\"marked\"";
      if (!c.note.empty()) body_ += " title=\"" + html_escape(c.note) + "\"";
      body_ += ">" + html_escape(c.text) + "</" + tag + ">";
    }
    body_ += "</tr>\n";
  }
  body_ += "</tbody></table>\n";
}

void HtmlReport::figure(const std::string& svg, const std::string& caption) {
  std::string markup = svg;
  if (auto start = markup.find("<svg"); start != std::string::npos) markup = markup.substr(start);
  body_ += "<figure>\n" + markup + "\n<figcaption>" + html_escape(caption) + "</figcaption>\n</figure>\n";
}

std::string HtmlReport::render() const {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                    html_escape(title_) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>" +
                    html_escape(title_) + "</h1>\n<nav><ol>\n";
  for (const auto& [id, heading] : toc_)
    out += "<li><a href=\"#" + html_escape(id) + "\">" + html_escape(heading) + "</a></li>\n";
  out += "</ol></nav>\n" + body_;
  if (in_section_) out += "</section>\n";
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace nashgrid
