#include "cli/report_html.h"

#include <fmt/format.h>

#include <cctype>
#include <set>

#include "cli/report_highlight.h"
#include "cli/verify_report.h"
#include "common/xml_escape.h"

namespace rc::cli {

namespace {

std::string esc(std::string_view s) { return xmlEscape(s); }

// Our own style: no web fonts, no framework; the diagram classes come from svg.cpp's markup.
constexpr const char* kStyle = R"css(
body { font-family: sans-serif; margin: 0; color: #222; background: #fafafa; }
header { background: #2b4a6f; color: white; padding: 12px 24px; }
header h1 { margin: 0; font-size: 22px; }
nav a { color: #cfe0f5; margin-right: 16px; }
main { padding: 8px 24px 48px; }
section.project { margin-bottom: 32px; }
h2 { border-bottom: 2px solid #2b4a6f; padding-bottom: 4px; }
h3 { margin-top: 28px; }
table { border-collapse: collapse; margin: 8px 0; background: white; }
th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: left; vertical-align: top; font-size: 13px; }
th { background: #e8eef5; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.verdict-holds { color: #1b7a2b; font-weight: bold; }
.verdict-fails { color: #b3261e; font-weight: bold; }
.verdict-error, .verdict-unsupported { color: #8a5a00; font-weight: bold; }
pre { background: white; border: 1px solid #ccc; padding: 8px; overflow-x: auto; font-size: 12px; }
.diagram { background: white; border: 1px solid #ccc; display: inline-block; max-width: 100%; overflow: auto; }
.diagram svg { max-width: 100%; height: auto; }
.counterexample { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start; }
.counterexample .steps { flex: 0 1 520px; }
.counterexample .diagram { flex: 1 1 480px; }
tr.step { cursor: pointer; }
tr.step:hover { background: #eef4fb; }
tr.step.current { background: #fff3c4; }
tr.step.failing td:first-child { border-left: 4px solid #b3261e; }
tr.step.failing { background: #fdecea; }
tr.loop td { font-style: italic; background: #f4f4f4; }
.failure { color: #b3261e; }
g.visited > rect, g.visited > ellipse, g.visited > circle { stroke: #e07b00 !important; stroke-width: 3px !important; }
g.visited > path { stroke: #e07b00 !important; stroke-width: 2.5px !important; }
g.failing > rect, g.failing > ellipse, g.failing > circle { stroke: #b3261e !important; stroke-width: 4px !important; fill: #fde7e4 !important; }
g.current > rect, g.current > ellipse, g.current > circle { fill: #fff3c4 !important; }
g.current > path { stroke: #1f6fd1 !important; stroke-width: 3px !important; }
.muted { color: #777; }
)css";

// Clicking a step shows where it is: its states and transition get class `current`.
constexpr const char* kScript = R"js(
document.querySelectorAll('.counterexample').forEach(function (ce) {
  var rows = ce.querySelectorAll('tr.step');
  rows.forEach(function (row) {
    row.addEventListener('click', function () {
      rows.forEach(function (r) { r.classList.remove('current'); });
      ce.querySelectorAll('g.current').forEach(function (g) { g.classList.remove('current'); });
      row.classList.add('current');
      (row.getAttribute('data-ids') || '').split(' ').forEach(function (id) {
        if (!id) return;
        ce.querySelectorAll('g[id]').forEach(function (g) { if (g.id === id) g.classList.add('current'); });
      });
    });
  });
});
// Tells a headless browser (tests/cli/report_browser_test.cpp) that the script ran to its end.
document.documentElement.setAttribute('data-report-script', 'done');
)js";

const char* verdictClass(verify::AssertionVerdict v) {
  switch (v) {
    case verify::AssertionVerdict::Holds: return "verdict-holds";
    case verify::AssertionVerdict::Fails: return "verdict-fails";
    case verify::AssertionVerdict::Unsupported: return "verdict-unsupported";
    case verify::AssertionVerdict::Error: return "verdict-error";
  }
  return "";
}

std::string anchor(std::size_t project, const std::string& what) {
  std::string out = fmt::format("p{}-", project);
  for (char c : what) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return out;
}

std::string verdictCell(verify::AssertionVerdict v) {
  return fmt::format("<td class=\"{}\">{}</td>", verdictClass(v), verdictWord(v));
}

std::string diagnosticsHtml(const ReportProject& p) {
  std::string out = "<h3>Diagnostics (<code>check</code>)</h3>\n";
  if (p.diagnostics.empty()) return out + "<p>No errors, no warnings.</p>\n";
  out += fmt::format("<p>{} error{}, {} warning{}.</p>\n<pre>", p.errors, p.errors == 1 ? "" : "s", p.warnings,
                     p.warnings == 1 ? "" : "s");
  for (const auto& d : p.diagnostics) out += esc(d);
  return out + "</pre>\n";
}

// A verdict's notes without the value warning they may end with (withOutOfBoundsSummary): it is
// long and usually the same for every assertion, so the table says so and lists them once below.
std::string shortNotes(const std::string& message) {
  auto at = message.find("warning: ");
  if (at == std::string::npos || (at != 0 && message.compare(at - 2, 2, "; ") != 0)) return esc(message);
  std::string kept = message.substr(0, at == 0 ? 0 : at - 2);
  return esc(kept) + (kept.empty() ? "" : "; ") + "<span class=\"muted\">values saturated (see the warnings)</span>";
}

std::string verificationTable(const ReportProject& p, std::size_t index) {
  std::string out = "<h3>Verification</h3>\n";
  if (!p.verified) return out + "<p class=\"muted\">Not verified: the model has errors.</p>\n";
  if (p.results.empty()) return out + "<p class=\"muted\">The project has no assertions.</p>\n";
  out += "<table class=\"verification\">\n<tr><th>assertion</th><th>file</th><th>semantics</th><th>verdict</th>"
         "<th>states</th><th>seconds</th><th>notes</th></tr>\n";
  for (const auto& r : p.results) {
    auto row = [&](const std::string& semantics, verify::AssertionVerdict v, std::uint64_t states, double seconds,
                   const std::string& message, bool linked) {
      std::string name = esc(r.name);
      if (linked) name = fmt::format("<a href=\"#{}\">{}</a>", anchor(index, r.name + "-" + semantics), name);
      out += fmt::format("<tr><td>{}</td><td>{}:{}</td><td>{}</td>{}<td class=\"num\">{}</td><td class=\"num\">{:.2f}</td><td>{}</td></tr>\n",
                         name, esc(r.file), r.line, esc(semantics), verdictCell(v), states, seconds, shortNotes(message));
    };
    if (r.results.empty()) row(r.semantics, r.verdict, r.states, r.seconds, r.message, false);
    for (const auto& s : r.results) row(s.semantics, s.verdict, s.states, s.seconds, s.message, s.counterexample.has_value());
  }
  out += "</table>\n";
  if (!p.verifyWarnings.empty()) {
    out += "<details><summary>warnings of the checks</summary><pre>";
    for (const auto& w : p.verifyWarnings) out += esc(w) + "\n";
    out += "</pre></details>\n";
  }
  return out;
}

std::string stepTable(const verify::RenderedBehaviour& b, const std::vector<StepHighlight>* highlight) {
  std::string out = "<table class=\"steps\">\n<tr><th>#</th><th>event</th><th>configuration</th></tr>\n";
  for (std::size_t i = 0; i < b.steps.size(); ++i) {
    if (b.loopStart != 0 && i == b.loopStart)
      out += "<tr class=\"loop\"><td colspan=\"3\">then, repeating forever:</td></tr>\n";
    const auto& step = b.steps[i];
    std::string ids;
    if (highlight) {
      for (const auto& id : (*highlight)[i].nodes) ids += (ids.empty() ? "" : " ") + id;
      for (const auto& id : (*highlight)[i].transitions) ids += (ids.empty() ? "" : " ") + id;
    }
    const bool last = i + 1 == b.steps.size();
    std::string config;
    for (const auto& m : step.configuration) config += (config.empty() ? "" : "<br>") + esc(configurationLine(m));
    out += fmt::format("<tr class=\"step{}\" data-ids=\"{}\"><td class=\"num\">{}</td><td>{}</td><td>{}</td></tr>\n",
                       last ? " failing" : "", esc(ids), i, i == 0 ? "start" : esc(step.event), config);
  }
  out += fmt::format("<tr class=\"failure\"><td></td><td colspan=\"2\" class=\"failure\">{}</td></tr>\n", esc(b.failure));
  return out + "</table>\n";
}

std::string counterexamplesHtml(const ReportProject& p, std::size_t index) {
  std::string out;
  for (const auto& r : p.results) {
    for (const auto& s : r.results) {
      if (!s.counterexample) continue;
      const auto& b = *s.counterexample;
      if (out.empty()) out = "<h3>Counter-examples</h3>\n";
      out += fmt::format("<h4 id=\"{}\">{} <span class=\"muted\">({}:{}, {} semantics)</span></h4>\n",
                         anchor(index, r.name + "-" + s.semantics), esc(r.name), esc(r.file), r.line, esc(s.semantics));
      if (b.steps.empty()) {
        out += fmt::format("<p class=\"failure\">{}</p>\n", esc(b.failure));
        continue;
      }
      out += fmt::format("<p>trace: <code>&lt;{}&gt;</code></p>\n", esc(fmt::format("{}", fmt::join(b.trace, ", "))));
      // The first machine diagram the counter-example's configurations are in.
      const ReportDiagram* shown = nullptr;
      for (const auto& step : b.steps)
        for (const auto& m : step.configuration)
          for (const auto& d : p.diagrams)
            if (!shown && !d.svg.empty() && (d.kind == "stm" || d.kind == "operation") && showsMachine(d.graph, m.name))
              shown = &d;
      std::vector<StepHighlight> highlight;
      if (shown) highlight = highlightSteps(shown->graph, b);
      out += fmt::format("<div class=\"counterexample\" data-assertion=\"{}\">\n<div class=\"steps\">\n", esc(r.name));
      out += stepTable(b, shown ? &highlight : nullptr);
      out += "</div>\n";
      if (shown) {
        std::set<std::string> visited, failing;
        for (const auto& h : highlight) {
          visited.insert(h.nodes.begin(), h.nodes.end());
          visited.insert(h.transitions.begin(), h.transitions.end());
        }
        // The failing step: the last one that is in this machine.
        for (auto it = highlight.rbegin(); it != highlight.rend(); ++it)
          if (!it->nodes.empty()) {
            failing.insert(it->nodes.back());
            break;
          }
        out += fmt::format("<div class=\"diagram\" title=\"{}\">\n{}</div>\n", esc(shown->qualifiedName),
                           highlightSvg(shown->svg, visited, failing));
      }
      out += "</div>\n";
    }
  }
  return out;
}

// The scenario's run: does its trace conform, the summary, the two pictures (inline SVG).
std::string simulationHtml(const ReportProject& p, std::size_t index) {
  if (!p.simulation) return "";
  const ReportSimulation& s = *p.simulation;
  std::string out = fmt::format("<h3 id=\"{}\">Simulation (<code>simulate</code>)</h3>\n", anchor(index, "simulation"));
  out += fmt::format("<p>scenario <code>{}</code>{}; the run's files are in <code>{}</code>.</p>\n", esc(s.scenario),
                     s.module.empty() ? "" : ", module <b>" + esc(s.module) + "</b>", esc(s.folder));
  if (!s.error.empty()) return out + fmt::format("<p class=\"muted simulation-error\">{}</p>\n", esc(s.error));
  out += fmt::format("<p class=\"conformance\">trace: <span class=\"{}\">{}</span> — {}</p>\n",
                     s.conforms ? "verdict-holds" : "verdict-fails", s.conforms ? "conforms" : "does not conform",
                     esc(s.conformance));
  if (s.status == 1) out += "<p class=\"failure\">The controller reported missed deadlines.</p>\n";
  if (s.status == 3) out += "<p class=\"failure\">The controller stopped on a livelock.</p>\n";
  if (!s.summary.empty()) {
    out += "<table class=\"simulation-summary\">\n";
    for (const auto& [what, value] : s.summary)
      out += fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", esc(what), esc(value));
    out += "</table>\n";
  }
  for (const std::string* svg : {&s.trajectorySvg, &s.timelineSvg})
    if (!svg->empty()) out += "<div class=\"diagram simulation\">\n" + *svg + "</div>\n";
  return out;
}

std::string diagramsHtml(const ReportProject& p, std::size_t index) {
  std::string out = "<h3>Elements</h3>\n";
  if (p.diagrams.empty()) return out + "<p class=\"muted\">No elements to draw.</p>\n";
  out += "<ul>\n";
  for (const auto& d : p.diagrams)
    out += fmt::format("<li><a href=\"#{}\">{} {}</a></li>\n", anchor(index, "el-" + d.qualifiedName), esc(d.kind),
                       esc(d.qualifiedName));
  out += "</ul>\n";
  for (const auto& d : p.diagrams) {
    out += fmt::format("<h4 id=\"{}\">{} {}</h4>\n", anchor(index, "el-" + d.qualifiedName), esc(d.kind), esc(d.qualifiedName));
    if (!d.error.empty()) out += fmt::format("<p class=\"failure\">cannot draw: {}</p>\n", esc(d.error));
    else out += "<div class=\"diagram\">\n" + d.svg + "</div>\n";
  }
  return out;
}

std::string codeHtml(const ReportProject& p) {
  if (p.code.empty()) return "";
  std::string out = "<h3>Generated code (<code>generate</code>)</h3>\n";
  for (const auto& c : p.code) {
    if (!c.error.empty()) {
      out += fmt::format("<p>{}: <span class=\"failure\">{}</span></p>\n", esc(c.module), esc(c.error));
      continue;
    }
    std::size_t lines = 0;
    for (const auto& f : c.files) lines += f.second;
    out += fmt::format("<p>module <b>{}</b>: program <code>{}</code>, {} files, {} lines.</p>\n", esc(c.module),
                       esc(c.programName), c.files.size(), lines);
    out += "<details><summary>the files</summary>\n<table class=\"code\">\n<tr><th>file</th><th>lines</th></tr>\n";
    for (const auto& [path, n] : c.files) out += fmt::format("<tr><td>{}</td><td class=\"num\">{}</td></tr>\n", esc(path), n);
    out += "</table>\n</details>\n";
  }
  return out;
}

}  // namespace

std::string renderReportHtml(const std::vector<ReportProject>& projects) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>RoboChart report</title>\n";
  out += std::string("<style>") + kStyle + "</style>\n</head>\n<body>\n<header>\n<h1>RoboChart report</h1>\n<nav>";
  for (std::size_t i = 0; i < projects.size(); ++i)
    out += fmt::format("<a href=\"#{}\">{}</a>", anchor(i, "project"), esc(projects[i].label));
  out += "</nav>\n</header>\n<main>\n";
  for (std::size_t i = 0; i < projects.size(); ++i) {
    const auto& p = projects[i];
    out += fmt::format("<section class=\"project\" id=\"{}\">\n<h2>{}</h2>\n", anchor(i, "project"), esc(p.label));
    std::size_t holds = 0, fails = 0, other = 0;
    for (const auto& r : p.results)
      (r.verdict == verify::AssertionVerdict::Holds ? holds : r.verdict == verify::AssertionVerdict::Fails ? fails : other)++;
    out += fmt::format("<p class=\"summary\">{} element{} drawn; {} error{}, {} warning{}; {} assertion{}: {} hold, {} fail, {} other.</p>\n",
                       p.diagrams.size(), p.diagrams.size() == 1 ? "" : "s", p.errors, p.errors == 1 ? "" : "s", p.warnings,
                       p.warnings == 1 ? "" : "s", p.results.size(), p.results.size() == 1 ? "" : "s", holds, fails, other);
    out += diagnosticsHtml(p);
    out += verificationTable(p, i);
    out += counterexamplesHtml(p, i);
    out += codeHtml(p);
    out += simulationHtml(p, i);
    out += diagramsHtml(p, i);
    out += "</section>\n";
  }
  out += std::string("</main>\n<script>") + kScript + "</script>\n</body>\n</html>\n";
  return out;
}

}  // namespace rc::cli
