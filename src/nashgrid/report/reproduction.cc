#include "nashgrid/report/reproduction.h"

#include <fmt/format.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <chrono>
#include <ostream>

#include "nashgrid/core/atomic_file.h"
#include "nashgrid/core/error.h"
#include "nashgrid/core/interrupt.h"
#include "nashgrid/report/reproduction_context.h"

namespace nashgrid {

namespace {
using json = nlohmann::ordered_json;

std::string machine_text() {
  utsname u{};
  std::string os = ::uname(&u) == 0 ? std::string(u.sysname) + " " + u.release + " " + u.machine : "unknown";
  long cores = ::sysconf(_SC_NPROCESSORS_ONLN);
  return fmt::format("{}, {} cores", os, cores);
}

std::string utc_now() {
  auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}
}  // namespace

void ReproductionContext::figure(const PlotFigure& fig, const std::string& stem, const std::string& caption) {
  PlotOutcome out = render_plot(fig, options.out_dir / "figures" / stem);
  if (!out.rendered) {
    html.paragraph("[figure " + stem + " not drawn: " + out.message + "]");
    return;
  }
  for (const auto& f : out.files)
    if (f.extension() == ".svg") html.figure(read_file(f), caption);
}

void ReproductionContext::data_file(const std::string& name, const std::string& content) {
  write_file_atomically(options.out_dir / "data" / name, content);
}

ReproductionSummary reproduce_paper(const ReproductionOptions& options, std::ostream& log) {
  if (options.seeds < 0) throw InputError({"", 0, 0, "--seeds"}, "must be >= 0 (0 = the default)");
  if (options.jobs < 0) throw InputError({"", 0, 0, "--jobs"}, "must be >= 0 (0 = one per core)");
  const auto t0 = std::chrono::steady_clock::now();
  HtmlReport html(
      "A Game Theoretic Analysis of Multi-Robot-On-the-Grid Environments, recomputed by nashgrid");
  html.raw(
      "<p class=\"note\">Every number on this page is computed by nashgrid from the scenarios' rules "
      "(exactly, "
      "in rational arithmetic, where it says so). The paper's published numbers stand beside ours; a marked "
      "cell is one where they differ, with the reason. The published numbers come from "
      "data/paper_published.json and are never used as expected results.</p>\n");
  json numbers = json::object();
  ReproductionContext ctx{options, log, html, numbers};
  ctx.seeds = options.seeds > 0 ? options.seeds : (options.quick ? 3 : 20);

  // A signal (Ctrl-C where the caller listens: the command, the Python module) stops the run
  // between sections and inside the learning batches; report.html is then not written.
  for (auto* section :
       {write_analysis_sections, write_viewer_section, write_learning_sections, write_more_robots_section}) {
    throw_if_interrupted("the reproduction");
    section(ctx);
  }
  throw_if_interrupted("the reproduction");

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  html.begin_section("settings", "Settings of this run");
  HtmlTable t;
  t.id = "settings-table";
  t.header = {"setting", "value"};
  t.rows = {{HtmlCell::row_header("command"),
             {options.command_line.empty() ? "nashgrid reproduce" : options.command_line}},
            {HtmlCell::row_header("mode"), {options.quick ? "--quick" : "full"}},
            {HtmlCell::row_header("seeds per setting"), {std::to_string(ctx.seeds)}},
            {HtmlCell::row_header("base seed"), {std::to_string(options.seed)}},
            {HtmlCell::row_header("worker threads"),
             {std::to_string(options.jobs) + " (results do not depend on it)"}},
            {HtmlCell::row_header("learning budget"), {numbers["learning_budget"].dump()}},
            {HtmlCell::row_header("nashgrid"), {"0.1.0"}},
            {HtmlCell::row_header("compiler"), {std::string("g++ ") + __VERSION__}},
            {HtmlCell::row_header("machine"), {machine_text()}},
            {HtmlCell::row_header("date"), {utc_now()}},
            {HtmlCell::row_header("run time"), {fmt::format("{:.1f} s", seconds)}},
            {{"published numbers compared", false, "", true},
             {fmt::format("{} ({} differ from ours)", ctx.compared, ctx.differences)}}};
  html.table(t);
  numbers["settings"] = {{"quick", options.quick},   {"seeds", ctx.seeds},
                         {"seed", options.seed},     {"jobs", options.jobs},
                         {"seconds", seconds},       {"machine", machine_text()},
                         {"compared", ctx.compared}, {"differences", ctx.differences}};
  write_file_atomically(options.out_dir / "numbers.json", numbers.dump(2) + "\n");
  auto report = options.out_dir / "report.html";
  write_file_atomically(report, html.render());
  return {report, seconds, ctx.compared, ctx.differences};
}

}  // namespace nashgrid
