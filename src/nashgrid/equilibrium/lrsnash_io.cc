#include "nashgrid/equilibrium/lrsnash_io.h"

#include <sstream>

#include "nashgrid/core/error.h"

namespace nashgrid {

namespace {
template <class T>
std::string write(const Bimatrix<T>& g, std::string (*fmt)(const T&)) {
  std::string s = std::to_string(g.rows) + " " + std::to_string(g.cols) + "\n\n";
  for (const auto* mat : {&g.a, &g.b}) {
    for (int i = 0; i < g.rows; ++i) {
      for (int j = 0; j < g.cols; ++j) {
        if (j) s += ' ';
        s += fmt((*mat)[static_cast<std::size_t>(i) * g.cols + j]);
      }
      s += '\n';
    }
    s += '\n';
  }
  return s;
}
std::string fmt_rational(const Rational& q) { return to_string(q); }
std::string fmt_double(const double& d) { return to_string(rational_from_double(d)); }
}  // namespace

std::string to_lrsnash_input(const Bimatrix<Rational>& game) { return write(game, fmt_rational); }
std::string to_lrsnash_input(const Bimatrix<double>& game) { return write(game, fmt_double); }

std::vector<Equilibrium<Rational>> parse_lrsnash_output(const std::string& text, int rows, int cols) {
  std::vector<Equilibrium<Rational>> out;
  std::vector<std::pair<std::vector<Rational>, Rational>> xs, ys;  // strategy, the other's payoff
  auto flush = [&] {
    for (const auto& [x, w] : xs)
      for (const auto& [y, v] : ys) out.push_back({{x, y}, {v, w}});
    xs.clear();
    ys.clear();
  };
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string tok;
    if (!(ls >> tok)) {
      if (!xs.empty() && !ys.empty()) flush();
      continue;
    }
    if (tok[0] == '*') continue;
    if (tok != "1" && tok != "2")
      throw Error("lrsnash output line " + std::to_string(line_no) + ": unexpected '" + tok + "'");
    const int dim = tok == "1" ? rows : cols;
    std::vector<Rational> s;
    std::string t;
    while (ls >> t) {
      auto q = parse_rational(t);
      if (!q) throw Error("lrsnash output line " + std::to_string(line_no) + ": not a number '" + t + "'");
      s.push_back(*q);
    }
    if (static_cast<int>(s.size()) != dim + 1)
      throw Error("lrsnash output line " + std::to_string(line_no) + ": expected " + std::to_string(dim + 1) +
                  " numbers");
    Rational pay = s.back();
    s.pop_back();
    (tok == "1" ? xs : ys).emplace_back(std::move(s), std::move(pay));
  }
  if (!xs.empty() && !ys.empty()) flush();
  return out;
}

}  // namespace nashgrid
