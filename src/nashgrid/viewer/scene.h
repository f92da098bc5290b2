// A drawing as a flat list of shapes (polygons, circles, text, arrows) in one coordinate
// space, y growing downwards, so that the same picture of a map can be written as SVG (the
// page, the animated export) and as a gnuplot script (the PNG strip) without two drawing codes.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace nashgrid {

using Point = std::array<double, 2>;

struct Shape {
  enum class Kind { kPolygon, kCircle, kText, kArrow, kLine, kPolygons };
  Kind kind = Kind::kPolygon;
  std::vector<Point> points;  // polygon corners; circle or text: the centre; arrow or line: from, to
  std::vector<int> corners;   // kPolygons: many polygons in one shape, corners of each in turn
  double radius = 0;          // circles
  std::string text;           // text
  double font_size = 12;
  std::string fill = "none", stroke = "none";
  double stroke_width = 1;
  bool dashed = false;
  bool bold = false;
  bool left = false;      // text: anchored at its left end instead of its centre
  std::string css_class;  // SVG only (the page's script finds shapes by class)
};

struct Scene {
  double width = 0, height = 0;
  std::vector<Shape> shapes;

  void polygon(std::vector<Point> corners, std::string fill, std::string stroke, double stroke_width = 1,
               std::string css_class = "");
  // Many polygons drawn alike as one shape (one SVG path: big maps stay light pages).
  void polygons(const std::vector<std::vector<Point>>& each, std::string fill, std::string stroke,
                double stroke_width = 1, std::string css_class = "");
  void circle(Point centre, double radius, std::string fill, std::string stroke, double stroke_width = 1,
              std::string css_class = "");
  void text(Point centre, std::string text, double font_size, std::string fill, bool bold = false,
            std::string css_class = "");
  // Text starting at `at` (legends).
  void left_text(Point at, std::string text, double font_size, std::string fill);
  void arrow(Point from, Point to, std::string stroke, double stroke_width, bool dashed = false,
             std::string css_class = "");
  void line(Point from, Point to, std::string stroke, double stroke_width, bool dashed = false);
  // Appends `other` moved by (dx, dy).
  void add(const Scene& other, double dx, double dy);
};

std::string xml_escape(const std::string& text);
// The shapes as SVG elements (no <svg> wrapper), numbers rounded to 0.1.
std::string svg_shapes(const std::vector<Shape>& shapes);
// A whole SVG document; `defs` (markers) are included. `extra` goes in before </svg>.
std::string svg_document(const Scene& scene, const std::string& extra = "", const std::string& id = "");
// A gnuplot script drawing the scene to `png_path` with the pngcairo terminal, `scale`
// pixels per unit.
std::string gnuplot_scene_script(const Scene& scene, const std::string& png_path, double scale = 1);

}  // namespace nashgrid
