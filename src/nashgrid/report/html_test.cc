#include "nashgrid/report/html.h"

#include <gtest/gtest.h>

namespace nashgrid {
namespace {

TEST(Html, EscapesTextAndNumbersSections) {
  HtmlReport r("A <b> & c");
  r.begin_section("one", "First");
  r.paragraph("x < y & \"z\"");
  r.begin_section("two", "Second");
  HtmlTable t;
  t.caption = "T";
  t.header = {"", "R"};
  t.rows = {{{"L", false, "", true}, {"97", true, "differs"}}};
  r.table(t);
  r.figure("<?xml version=\"1.0\"?>\n<svg width=\"10\" height=\"10\"></svg>", "fig");
  std::string html = r.render();
  EXPECT_NE(html.find("<title>A &lt;b&gt; &amp; c</title>"), std::string::npos);
  EXPECT_NE(html.find("x &lt; y &amp; &quot;z&quot;"), std::string::npos);
  EXPECT_NE(html.find("<h2>1. First</h2>"), std::string::npos);
  EXPECT_NE(html.find("<h2>2. Second</h2>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"marked\" title=\"differs\">97</td>"), std::string::npos);
  EXPECT_NE(html.find("<th>L</th>"), std::string::npos);
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  // Sections are balanced.
  std::size_t open = 0, close = 0;
  for (std::size_t p = 0; (p = html.find("<section", p)) != std::string::npos; ++p) ++open;
  for (std::size_t p = 0; (p = html.find("</section>", p)) != std::string::npos; ++p) ++close;
  EXPECT_EQ(open, 2u);
  EXPECT_EQ(close, 2u);
}

}  // namespace
}  // namespace nashgrid
