// A small builder for the self-contained reproduction report: one HTML page with inline CSS
// and inline SVG figures, readable without scripts or network. Text is escaped here, so
// callers pass plain text; only `raw()` and SVG figures carry markup.
#pragma once

#include <string>
#include <vector>

namespace nashgrid {

std::string html_escape(const std::string& text);

struct HtmlCell {
  HtmlCell(std::string t = "", bool m = false, std::string n = "", bool h = false)
      : text(std::move(t)), marked(m), note(std::move(n)), header(h) {}
  HtmlCell(const char* t) : HtmlCell(std::string(t)) {}
  static HtmlCell row_header(std::string t) { return HtmlCell(std::move(t), false, "", true); }

  std::string text;
  bool marked = false;  // drawn highlighted (a value that differs from the paper, an equilibrium)
  std::string note;     // shown as a tooltip and, when marked, as a footnote-style title
  bool header = false;  // a row header cell (<th>)
};

struct HtmlTable {
  std::string id;  // anchor, e.g. "table-1-ours"
  std::string caption;
  std::vector<std::string> header;  // column headings; may be empty
  std::vector<std::vector<HtmlCell>> rows;
  std::string css_class;  // extra class for styling, e.g. "qtable"
};

class HtmlReport {
 public:
  explicit HtmlReport(std::string title);

  // Sections are numbered in the order they are opened; `id` becomes the anchor.
  void begin_section(const std::string& id, const std::string& heading);
  void subheading(const std::string& text);
  void paragraph(const std::string& text);
  void raw(const std::string& html);
  void table(const HtmlTable& table);
  // `svg` is the markup of an SVG document (an XML prolog, if any, is removed).
  void figure(const std::string& svg, const std::string& caption);
  void preformatted(const std::string& text);

  std::string render() const;

 private:
  void close_section();
  std::string title_;
  std::string body_;
  std::vector<std::pair<std::string, std::string>> toc_;
  bool in_section_ = false;
};

}  // namespace nashgrid
