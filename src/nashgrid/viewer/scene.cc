#include "nashgrid/viewer/scene.h"

#include <cmath>
#include <cstdio>

namespace nashgrid {
namespace {

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", std::round(x * 10) / 10 + 0.0);
  std::string s = buf;
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  if (s == "-0") s = "0";
  return s;
}

std::string attr_class(const std::string& c) { return c.empty() ? "" : " class=\"" + xml_escape(c) + "\""; }

std::string paint(const Shape& s) {
  std::string out = " fill=\"" + s.fill + "\"";
  if (s.stroke != "none")
    out += " stroke=\"" + s.stroke + "\" stroke-width=\"" + num(s.stroke_width) + "\"" +
           (s.dashed ? " stroke-dasharray=\"4 3\"" : "");
  return out;
}

// Arrows stop short of the far centre so the head does not hide under a robot.
Point shortened(Point from, Point to, double by) {
  double dx = to[0] - from[0], dy = to[1] - from[1];
  double len = std::hypot(dx, dy);
  if (len <= 2 * by) return to;
  return {to[0] - dx / len * by, to[1] - dy / len * by};
}

std::string gp_quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string gp_colour(const std::string& c) { return "rgb " + gp_quote(c == "none" ? "#ffffff" : c); }

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void Scene::polygon(std::vector<Point> corners, std::string fill, std::string stroke, double stroke_width,
                    std::string css_class) {
  Shape s;
  s.kind = Shape::Kind::kPolygon;
  s.points = std::move(corners);
  s.fill = std::move(fill);
  s.stroke = std::move(stroke);
  s.stroke_width = stroke_width;
  s.css_class = std::move(css_class);
  shapes.push_back(std::move(s));
}

void Scene::polygons(const std::vector<std::vector<Point>>& each, std::string fill, std::string stroke,
                     double stroke_width, std::string css_class) {
  if (each.empty()) return;
  polygon({}, std::move(fill), std::move(stroke), stroke_width, std::move(css_class));
  Shape& s = shapes.back();
  s.kind = Shape::Kind::kPolygons;
  for (const auto& p : each) {
    s.points.insert(s.points.end(), p.begin(), p.end());
    s.corners.push_back(static_cast<int>(p.size()));
  }
}

void Scene::circle(Point centre, double radius, std::string fill, std::string stroke, double stroke_width,
                   std::string css_class) {
  Shape s;
  s.kind = Shape::Kind::kCircle;
  s.points = {centre};
  s.radius = radius;
  s.fill = std::move(fill);
  s.stroke = std::move(stroke);
  s.stroke_width = stroke_width;
  s.css_class = std::move(css_class);
  shapes.push_back(std::move(s));
}

void Scene::text(Point centre, std::string t, double font_size, std::string fill, bool bold,
                 std::string css_class) {
  Shape s;
  s.kind = Shape::Kind::kText;
  s.points = {centre};
  s.text = std::move(t);
  s.font_size = font_size;
  s.fill = std::move(fill);
  s.bold = bold;
  s.css_class = std::move(css_class);
  shapes.push_back(std::move(s));
}

void Scene::left_text(Point at, std::string t, double font_size, std::string fill) {
  text(at, std::move(t), font_size, std::move(fill));
  shapes.back().left = true;
}

void Scene::arrow(Point from, Point to, std::string stroke, double stroke_width, bool dashed,
                  std::string css_class) {
  Shape s;
  s.kind = Shape::Kind::kArrow;
  s.points = {from, to};
  s.stroke = std::move(stroke);
  s.stroke_width = stroke_width;
  s.dashed = dashed;
  s.css_class = std::move(css_class);
  shapes.push_back(std::move(s));
}

void Scene::line(Point from, Point to, std::string stroke, double stroke_width, bool dashed) {
  Shape s;
  s.kind = Shape::Kind::kLine;
  s.points = {from, to};
  s.stroke = std::move(stroke);
  s.stroke_width = stroke_width;
  s.dashed = dashed;
  shapes.push_back(std::move(s));
}

void Scene::add(const Scene& other, double dx, double dy) {
  for (Shape s : other.shapes) {
    for (auto& p : s.points) p[0] += dx, p[1] += dy;
    shapes.push_back(std::move(s));
  }
}

std::string svg_shapes(const std::vector<Shape>& shapes) {
  std::string out;
  for (const auto& s : shapes) {
    switch (s.kind) {
      case Shape::Kind::kPolygon: {
        out += "<polygon points=\"";
        for (std::size_t i = 0; i < s.points.size(); ++i)
          out += (i ? " " : "") + num(s.points[i][0]) + "," + num(s.points[i][1]);
        out += "\"" + paint(s) + attr_class(s.css_class) + "/>\n";
        break;
      }
      case Shape::Kind::kPolygons: {
        out += "<path d=\"";
        std::size_t at = 0;
        for (int count : s.corners) {
          for (int i = 0; i < count; ++i, ++at)
            out += (i ? "L" : "M") + num(s.points[at][0]) + "," + num(s.points[at][1]);
          out += "Z";
        }
        out += "\"" + paint(s) + attr_class(s.css_class) + "/>\n";
        break;
      }
      case Shape::Kind::kCircle:
        out += "<circle cx=\"" + num(s.points[0][0]) + "\" cy=\"" + num(s.points[0][1]) + "\" r=\"" +
               num(s.radius) + "\"" + paint(s) + attr_class(s.css_class) + "/>\n";
        break;
      case Shape::Kind::kText:
        out += "<text x=\"" + num(s.points[0][0]) + "\" y=\"" + num(s.points[0][1]) + "\" text-anchor=\"" +
               (s.left ? "start" : "middle") + "\" dominant-baseline=\"central\" font-size=\"" +
               num(s.font_size) + "\" fill=\"" + s.fill + "\"" + (s.bold ? " font-weight=\"bold\"" : "") +
               attr_class(s.css_class) + ">" + xml_escape(s.text) + "</text>\n";
        break;
      case Shape::Kind::kArrow:
      case Shape::Kind::kLine: {
        Point to = s.kind == Shape::Kind::kArrow ? shortened(s.points[0], s.points[1], 4) : s.points[1];
        out += "<line x1=\"" + num(s.points[0][0]) + "\" y1=\"" + num(s.points[0][1]) + "\" x2=\"" +
               num(to[0]) + "\" y2=\"" + num(to[1]) + "\"" + paint(s) +
               (s.kind == Shape::Kind::kArrow ? " marker-end=\"url(#ng-head)\"" : "") +
               attr_class(s.css_class) + "/>\n";
        break;
      }
    }
  }
  return out;
}

std::string svg_document(const Scene& scene, const std::string& extra, const std::string& id) {
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\"" + (id.empty() ? "" : " id=\"" + id + "\"") +
                    " viewBox=\"0 0 " + num(scene.width) + " " + num(scene.height) + "\" width=\"" +
                    num(scene.width) + "\" height=\"" + num(scene.height) +
                    "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  out +=
      "<defs><marker id=\"ng-head\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" markerWidth=\"5\" "
      "markerHeight=\"5\" orient=\"auto-start-reverse\"><path d=\"M0,0 L10,5 L0,10 z\" "
      "fill=\"context-stroke\"/></marker></defs>\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  out += svg_shapes(scene.shapes) + extra + "</svg>\n";
  return out;
}

std::string gnuplot_scene_script(const Scene& scene, const std::string& png_path, double scale) {
  std::string out = "set terminal pngcairo size " + std::to_string(static_cast<int>(scene.width * scale)) +
                    "," + std::to_string(static_cast<int>(scene.height * scale)) +
                    " font 'DejaVu Sans,9' background rgb 'white'\nset output " + gp_quote(png_path) + "\n";
  out += "unset border\nunset tics\nunset key\nset margins 0,0,0,0\n";
  out += "set xrange [0:" + num(scene.width) + "]\nset yrange [" + num(scene.height) + ":0]\n";
  int object = 1, label = 1, arrow = 1;
  std::vector<Shape> flat;
  for (const auto& s : scene.shapes) {
    if (s.kind != Shape::Kind::kPolygons) {
      flat.push_back(s);
      continue;
    }
    std::size_t at = 0;
    for (int count : s.corners) {
      Shape one = s;
      one.kind = Shape::Kind::kPolygon;
      one.points.assign(s.points.begin() + static_cast<std::ptrdiff_t>(at),
                        s.points.begin() + static_cast<std::ptrdiff_t>(at + count));
      flat.push_back(std::move(one));
      at += count;
    }
  }
  for (const auto& s : flat) {
    switch (s.kind) {
      case Shape::Kind::kPolygon: {
        out += "set object " + std::to_string(object++) + " polygon from ";
        for (std::size_t i = 0; i <= s.points.size(); ++i) {
          const Point& p = s.points[i % s.points.size()];
          out += (i ? " to " : "") + num(p[0]) + "," + num(p[1]);
        }
        out += " fc " + gp_colour(s.fill) + (s.fill == "none" ? " fs empty" : " fs solid 1.0") +
               " border lc " + gp_colour(s.stroke == "none" ? s.fill : s.stroke) + " lw " +
               num(s.stroke_width * scale / 1.5) + " front\n";
        break;
      }
      case Shape::Kind::kCircle:
        out += "set object " + std::to_string(object++) + " circle at " + num(s.points[0][0]) + "," +
               num(s.points[0][1]) + " size " + num(s.radius) + " fc " + gp_colour(s.fill) +
               (s.fill == "none" ? " fs empty" : " fs solid 1.0") + " border lc " +
               gp_colour(s.stroke == "none" ? s.fill : s.stroke) + " lw " +
               num(s.stroke_width * scale / 1.5) + " front\n";
        break;
      case Shape::Kind::kText:
        out += "set label " + std::to_string(label++) + " " + gp_quote(s.text) + " at " +
               num(s.points[0][0]) + "," + num(s.points[0][1]) + (s.left ? " left" : " center") +
               " front noenhanced font '" + (s.bold ? "DejaVu Sans:Bold," : "DejaVu Sans,") +
               num(s.font_size * 0.75 * scale) + "' tc " + gp_colour(s.fill) + "\n";
        break;
      case Shape::Kind::kPolygons:
        break;  // split above
      case Shape::Kind::kArrow:
      case Shape::Kind::kLine: {
        Point to = s.kind == Shape::Kind::kArrow ? shortened(s.points[0], s.points[1], 4) : s.points[1];
        out += "set arrow " + std::to_string(arrow++) + " from " + num(s.points[0][0]) + "," +
               num(s.points[0][1]) + " to " + num(to[0]) + "," + num(to[1]) +
               (s.kind == Shape::Kind::kArrow ? " head filled" : " nohead") + " size screen 0.008,25 lc " +
               gp_colour(s.stroke) + " lw " + num(s.stroke_width * scale / 1.5) + (s.dashed ? " dt 2" : "") +
               " front\n";
        break;
      }
    }
  }
  out += "plot NaN notitle\nset output\n";
  return out;
}

}  // namespace nashgrid
