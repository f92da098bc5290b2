#include "nashgrid/report/plot.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/distributed.h"
#include "nashgrid/core/error.h"

namespace nashgrid {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "''";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out + "'";
}

std::string num(double v) {
  if (!std::isfinite(v)) return "NaN";  // gnuplot skips NaN points
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string series_data(const PlotSeries& s) {
  std::string out;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    out += num(s.x[i]) + " " + num(i < s.y.size() ? s.y[i] : NAN);
    if (!s.low.empty()) out += " " + num(s.low[i]) + " " + num(s.high[i]);
    out += '\n';
  }
  return out;
}

// Runs argv in folder cwd with stdout and stderr into `log`; returns the exit status (-1: could not run).
int run_process(const std::vector<std::string>& args, const std::filesystem::path& cwd,
                const std::filesystem::path& log) {
  pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(126);
    int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool on_path(const std::string& exe) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string p = path;
  std::size_t start = 0;
  while (start <= p.size()) {
    std::size_t end = p.find(':', start);
    if (end == std::string::npos) end = p.size();
    std::filesystem::path cand = std::filesystem::path(p.substr(start, end - start)) / exe;
    if (access(cand.c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

}  // namespace

bool gnuplot_available() { return on_path("gnuplot"); }

std::string gnuplot_script(const PlotFigure& f, const std::string& png_path, const std::string& svg_path) {
  std::string body;
  body += "set title " + quoted(f.title) + " noenhanced\n";
  body += "set xlabel " + quoted(f.xlabel) + " noenhanced\n";
  body += "set ylabel " + quoted(f.ylabel) + " noenhanced\n";
  body += "set key outside right top noenhanced\nset grid\nset style fill transparent solid 0.25 noborder\n";
  if (f.log_x) body += "set logscale x\n";
  if (f.log_y) body += "set logscale y\n";
  if (!f.x_categories.empty()) {
    body += "set xtics (";
    for (std::size_t i = 0; i < f.x_categories.size(); ++i)
      body += (i ? ", " : "") + quoted(f.x_categories[i]) + " " + std::to_string(i);
    body += ") rotate by -30\nset xrange [-0.6:" + std::to_string(f.x_categories.size()) + "-0.4]\n";
    body += "set boxwidth 0.6\n";
  }
  std::string plot = "plot ";
  int next_color = 1;
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    const auto& s = f.series[i];
    int color = s.color >= 0 ? s.color : next_color++;
    std::string file = quoted("series" + std::to_string(i) + ".dat");
    std::string title = s.title.empty() ? "notitle" : "title " + quoted(s.title);
    std::string lc = " lc " + std::to_string(color);
    std::string item;
    switch (s.style) {
      case PlotSeries::Style::kLines:
        item = file + " using 1:2 with lines lw 2" + lc;
        break;
      case PlotSeries::Style::kPoints:
        item = file + " using 1:2 with points pt 7" + lc;
        break;
      case PlotSeries::Style::kLinesPoints:
        item = file + " using 1:2 with linespoints lw 2 pt 7" + lc;
        break;
      case PlotSeries::Style::kErrorBars:
        item = file + " using 1:2:3:4 with yerrorbars pt 7 lw 2" + lc;
        break;
      case PlotSeries::Style::kBand:
        item = file + " using 1:3:4 with filledcurves" + lc;
        break;
      case PlotSeries::Style::kBoxes:
        item = file + " using 1:2 with boxes" + lc;
        break;
      case PlotSeries::Style::kSteps:
        item = file + " using 1:2 with histeps lw 2" + lc;
        break;
    }
    plot += (i ? ", \\\n     " : "") + item + " " + title;
  }
  if (f.series.empty()) plot = "plot NaN notitle";
  std::string script;
  script += "set terminal pngcairo size " + std::to_string(f.width) + "," + std::to_string(f.height) +
            " font 'Sans,10'\nset output " + quoted(png_path) + "\n" + body + plot + "\n";
  script += "set terminal svg size " + std::to_string(f.width) + "," + std::to_string(f.height) +
            " dynamic font 'Sans,10'\nset output " + quoted(svg_path) + "\nreplot\nset output\n";
  return script;
}

namespace {

// A private temporary folder for one gnuplot run, removed afterwards.
struct GnuplotFolder {
  std::filesystem::path dir;
  GnuplotFolder() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "nashgrid-plot-XXXXXX").string();
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back(0);
    if (!mkdtemp(buf.data())) throw IoError("cannot create a temporary folder for gnuplot");
    dir = buf.data();
  }
  ~GnuplotFolder() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  // Runs figure.gp there; an empty string when every expected output exists, else why not.
  std::string run(const std::vector<std::string>& outputs, const std::string& what) const {
    int status = run_process({"gnuplot", "figure.gp"}, dir, dir / "gnuplot.log");
    bool ok = status == 0;
    for (const auto& o : outputs) ok = ok && std::filesystem::exists(dir / o);
    if (ok) return "";
    std::string log;
    try {
      log = read_file(dir / "gnuplot.log");
    } catch (const IoError&) {
    }
    return "gnuplot failed (status " + std::to_string(status) + ") on " + what + ": " + log;
  }
};

}  // namespace

PlotOutcome render_plot(const PlotFigure& figure, const std::filesystem::path& stem) {
  PlotOutcome out;
  // Under mpirun only rank 0 writes files (core/distributed.h): the others draw nothing.
  if (world().rank() != 0) return out;
  if (!gnuplot_available()) {
    out.message = "gnuplot not found on PATH: figure " + stem.string() + " not drawn (its CSV is written)";
    return out;
  }
  GnuplotFolder folder;
  const auto& dir = folder.dir;
  for (std::size_t i = 0; i < figure.series.size(); ++i)
    write_file_atomically(dir / ("series" + std::to_string(i) + ".dat"), series_data(figure.series[i]));
  write_file_atomically(dir / "figure.gp", gnuplot_script(figure, "figure.png", "figure.svg"));
  // gnuplot resolves the data and output names relative to its working directory.
  out.message = folder.run({"figure.png", "figure.svg"}, stem.string());
  if (!out.message.empty()) return out;
  std::filesystem::path png = stem, svg = stem;
  png += ".png";
  svg += ".svg";
  write_file_atomically(png, read_file(dir / "figure.png"));
  write_file_atomically(svg, read_file(dir / "figure.svg"));
  out.rendered = true;
  out.files = {png, svg};
  return out;
}

PlotOutcome render_gnuplot_png(const std::string& script, const std::filesystem::path& png) {
  PlotOutcome out;
  if (world().rank() != 0) return out;
  if (!gnuplot_available()) {
    out.message = "gnuplot not found on PATH: " + png.string() + " not drawn";
    return out;
  }
  GnuplotFolder folder;
  write_file_atomically(folder.dir / "figure.gp", script);
  out.message = folder.run({"figure.png"}, png.string());
  if (!out.message.empty()) return out;
  write_file_atomically(png, read_file(folder.dir / "figure.png"));
  out.rendered = true;
  out.files = {png};
  return out;
}

}  // namespace nashgrid
