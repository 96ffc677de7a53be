// The layout of a Graph with Graphviz's dot, in process (libgvc + libcgraph).
//
// Every node is a fixed-size shape whose size comes from our own text estimates (no font is
// measured), a composite's header is an HTML label with one fixed-size empty cell, and an edge
// label is a fixed-size node of its own that the edge goes through; so dot reserves exactly the
// room the SVG writer will fill and the result does not depend on installed fonts.
// Composite states are clusters (their name and actions are the cluster's label) holding two
// invisible anchor nodes, one kept above the children and one below (invisible edges): a
// transition into the composite itself ends at the upper anchor, one out of it starts at the
// lower, clipped at the cluster's border with lhead / ltail (compound=true). dot is bottom-up; the
// coordinates are flipped here once, so the Layout is in SVG's orientation.
// GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string&&` (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "diagram/diagram.h"

namespace rc::diagram {

namespace {

constexpr double kPointsPerInch = 72;
constexpr double kPad = 10;          // inside boxes, around text
constexpr double kNameLine = 16;     // the bold name line
constexpr double kLine = 14;         // an action or side-box line
constexpr double kLabelHeight = 16;  // an edge label

double nameWidth(const std::string& s) { return textWidth(s, kFontSize) * 1.08; }  // bold

// The size of a state's or block's name and lines.
Box headerSize(const Node& n) {
  double w = nameWidth(n.name);
  for (const auto& l : n.lines) w = std::max(w, textWidth(l, kSmallFontSize));
  double h = kPad / 2 + kNameLine + (n.lines.empty() ? 0 : 4 + kLine * n.lines.size()) + kPad / 2;
  // 10 % to spare: fonts wider than the estimate (DejaVu Sans) stay inside.
  return {0, 0, w * 1.1 + 2 * kPad, h};
}

// Width and height in pixels of a node as drawn.
Box nodeSize(const Node& n) {
  switch (n.kind) {
    case NodeKind::Initial: return {0, 0, 12, 12};
    case NodeKind::Junction: return {0, 0, 14, 14};
    case NodeKind::Final: return {0, 0, 18, 18};
    case NodeKind::Probabilistic: return {0, 0, 22, 22};
    case NodeKind::Port: return {0, 0, nameWidth(n.name) + 2 * kPad, 24};
    case NodeKind::State:
    case NodeKind::Block: {
      Box b = headerSize(n);
      b.w = std::max(b.w, n.kind == NodeKind::State ? 70.0 : 110.0);
      b.h = std::max(b.h, n.kind == NodeKind::State ? 36.0 : 48.0);
      return b;
    }
  }
  return {0, 0, 20, 20};
}

double labelWidth(const std::string& s) { return textWidth(s, kFontSize) + 6; }

std::string inches(double px) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", px / kPointsPerInch);
  return buf;
}

// An HTML label with one empty cell of exactly w × h points (a composite's header).
char* fixedLabel(Agraph_t* g, double w, double h) {
  std::string html = "<TABLE BORDER=\"0\" CELLBORDER=\"0\" CELLSPACING=\"0\" CELLPADDING=\"0\"><TR><TD FIXEDSIZE=\"TRUE\" WIDTH=\"" +
                     std::to_string(static_cast<int>(std::ceil(w))) + "\" HEIGHT=\"" +
                     std::to_string(static_cast<int>(std::ceil(h))) + "\"></TD></TR></TABLE>";
  return agstrdup_html(g, const_cast<char*>(html.c_str()));
}

void set(void* obj, const char* name, const std::string& value) {
  agsafeset(obj, const_cast<char*>(name), const_cast<char*>(value.c_str()), const_cast<char*>(""));
}
void setHtml(void* obj, const char* name, char* html) {
  agsafeset(obj, const_cast<char*>(name), html, const_cast<char*>(""));
}

// "n3" (not "n" + to_string: GCC 12's -Wrestrict false positive).
std::string indexed(const char* prefix, size_t i) {
  std::string s(prefix);
  s += std::to_string(i);
  return s;
}

int quietErrors(char*) { return 0; }

GVC_t* context() {
  static GVC_t* gvc = [] {
    agseterrf(quietErrors);
    agseterr(AGMAX);
    return gvContext();
  }();
  return gvc;
}

struct Frame {
  double top = 0, left = 0;  // dot's bounding box: UR.y and LL.x
  double ox = 0, oy = 0;     // where the graph goes in the SVG
  Point map(pointf p) const { return {ox + p.x - left, oy + top - p.y}; }
};

Box boxAround(const Frame& f, pointf center, double w, double h) {
  Point c = f.map(center);
  return {c.x - w / 2, c.y - h / 2, w, h};
}

}  // namespace

Point EdgeLayout::start() const {
  if (startArrow) return startTip;
  return bezier.empty() ? Point{} : bezier.front();
}
Point EdgeLayout::end() const {
  if (endArrow) return endTip;
  return bezier.empty() ? Point{} : bezier.back();
}

Layout layoutGraph(const Graph& graph) {
  if (graph.nodes.size() + graph.edges.size() > kMaxDrawnItems) {
    Layout tooLarge;
    tooLarge.tooLarge = true;
    tooLarge.error = "too large to draw: " + std::to_string(graph.nodes.size()) + " states, junctions or blocks and " +
                     std::to_string(graph.edges.size()) + " transitions or connections, more than " +
                     std::to_string(kMaxDrawnItems) + " in all";
    return tooLarge;
  }
  GVC_t* gvc = context();
  Agraph_t* g = agopen(const_cast<char*>("diagram"), Agdirected, nullptr);
  set(g, "compound", "true");
  set(g, "rankdir", "TB");
  set(g, "nodesep", "0.35");
  set(g, "ranksep", "0.5");
  set(g, "pad", "0");

  const size_t n = graph.nodes.size();
  std::vector<Agraph_t*> parentGraph(n, g), cluster(n, nullptr);
  // The node, or the composite's entry anchor (kept above its children) and exit anchor (below).
  std::vector<Agnode_t*> gvNode(n, nullptr), exitAnchor(n, nullptr);
  std::vector<Box> headers(n);
  // Parents come before their children in graph.nodes.
  for (size_t i = 0; i < n; ++i) {
    const Node& node = graph.nodes[i];
    Agraph_t* in = node.parent >= 0 ? cluster[node.parent] : g;
    if (!in) in = g;
    std::string name = indexed("n", i);
    if (node.composite) {
      headers[i] = headerSize(node);
      Agraph_t* c = agsubg(in, const_cast<char*>(("cluster_" + name).c_str()), 1);
      set(c, "labeljust", "l");
      set(c, "labelloc", "t");
      set(c, "margin", "12");
      setHtml(c, "label", fixedLabel(g, headers[i].w, headers[i].h));
      cluster[i] = c;
      auto anchor = [&](const char* prefix) {
        Agnode_t* a = agnode(c, const_cast<char*>((prefix + name).c_str()), 1);
        set(a, "shape", "point");
        set(a, "width", "0.01");
        set(a, "height", "0.01");
        set(a, "style", "invis");
        set(a, "label", "");
        return a;
      };
      gvNode[i] = anchor("anchor_in_");
      exitAnchor[i] = anchor("anchor_out_");
      continue;
    }
    Box size = nodeSize(node);
    headers[i] = size;
    Agnode_t* v = agnode(in, const_cast<char*>(name.c_str()), 1);
    bool round = node.kind != NodeKind::State && node.kind != NodeKind::Block && node.kind != NodeKind::Port;
    set(v, "shape", round ? "circle" : "box");
    set(v, "fixedsize", "true");
    set(v, "width", inches(size.w));
    set(v, "height", inches(size.h));
    set(v, "label", "");
    gvNode[i] = v;
  }

  auto into = [&](int i) { return gvNode[i]; };
  auto outOf = [&](int i) { return exitAnchor[i] ? exitAnchor[i] : gvNode[i]; };
  for (size_t i = 0; i < n; ++i) {
    int p = graph.nodes[i].parent;
    if (p < 0 || !exitAnchor[p]) continue;
    std::string name = indexed("keep", i);
    Agedge_t* down = agedge(g, into(p), into(static_cast<int>(i)), const_cast<char*>((name + "a").c_str()), 1);
    Agedge_t* up = agedge(g, outOf(static_cast<int>(i)), outOf(p), const_cast<char*>((name + "b").c_str()), 1);
    set(down, "style", "invis");
    set(up, "style", "invis");
  }

  Layout out;
  out.edges.resize(graph.edges.size());
  // Each edge is one dot edge, or two through its label's node: dot 2.42 corrupts its heap on
  // labelled flat edges inside clusters (flat_edges), so labels are fixed-size nodes of our own.
  std::vector<std::vector<Agedge_t*>> gvEdge(graph.edges.size());
  std::vector<Agnode_t*> labelNode(graph.edges.size(), nullptr);
  std::vector<bool> manualLoop(graph.edges.size(), false);
  for (size_t k = 0; k < graph.edges.size(); ++k) {
    const Edge& e = graph.edges[k];
    if (e.from < 0 || e.to < 0 || static_cast<size_t>(e.from) >= n || static_cast<size_t>(e.to) >= n) continue;
    // dot cannot route a loop from a cluster to itself: drawn by hand after the layout.
    if (e.from == e.to && graph.nodes[e.from].composite) {
      manualLoop[k] = true;
      continue;
    }
    auto edge = [&](Agnode_t* t, Agnode_t* h, const char* suffix, const char* dir) {
      Agedge_t* ge = agedge(g, t, h, const_cast<char*>((indexed("e", k) + suffix).c_str()), 1);
      set(ge, "dir", dir);
      set(ge, "arrowsize", "0.8");
      gvEdge[k].push_back(ge);
      return ge;
    };
    Agedge_t* first = nullptr;
    Agedge_t* last = nullptr;
    if (e.label.empty()) {
      first = last = edge(outOf(e.from), into(e.to), "", e.bidirectional ? "both" : "forward");
      // A composite's header stands above its entry anchor: one more rank keeps the arrow visible.
      if (graph.nodes[e.from].composite || graph.nodes[e.to].composite) set(first, "minlen", "2");
    } else {
      // The label node sits in the cluster that holds both ends.
      int p = graph.nodes[e.from].parent;
      Agraph_t* in = p >= 0 && p == graph.nodes[e.to].parent && cluster[p] ? cluster[p] : g;
      Agnode_t* l = agnode(in, const_cast<char*>(indexed("label", k).c_str()), 1);
      set(l, "shape", "box");
      set(l, "fixedsize", "true");
      set(l, "width", inches(labelWidth(e.label)));
      set(l, "height", inches(kLabelHeight));
      set(l, "label", "");
      labelNode[k] = l;
      first = edge(outOf(e.from), l, "a", e.bidirectional ? "back" : "none");
      last = edge(l, into(e.to), "b", "forward");
    }
    if (graph.nodes[e.from].composite) set(first, "ltail", agnameof(cluster[e.from]));
    if (graph.nodes[e.to].composite) set(last, "lhead", agnameof(cluster[e.to]));
  }

  if (!gvc || gvLayout(gvc, g, "dot") != 0) {
    // No dot layout plugin: libgvc6 registers its plugins when installed (libgvc6-config-update -c).
    out.error = "Graphviz's dot layout is not available (its plugins are not registered: run `libgvc6-config-update -c` as root)";
    agclose(g);
    return out;
  }

  boxf bb = GD_bb(g);
  double gw = std::max(0.0, bb.UR.x - bb.LL.x), gh = std::max(0.0, bb.UR.y - bb.LL.y);

  // The frame: title on top, the graph below it on the left, the side box on its right.
  const double margin = 10;
  out.frame = {margin, margin, 0, 0};
  out.titleBox = {margin + 10, margin + 6, nameWidth(graph.title) + 8, 18};
  Frame f;
  f.top = bb.UR.y;
  f.left = bb.LL.x;
  f.ox = margin + 16;
  f.oy = margin + 34;

  out.nodes.resize(n);
  out.headers.resize(n);
  for (size_t i = 0; i < n; ++i) {
    if (cluster[i]) {
      boxf cb = GD_bb(cluster[i]);
      Point ul = f.map({cb.LL.x, cb.UR.y});
      out.nodes[i] = {ul.x, ul.y, cb.UR.x - cb.LL.x, cb.UR.y - cb.LL.y};
      out.headers[i] = {ul.x, ul.y + 2, std::min(headers[i].w, out.nodes[i].w), headers[i].h};
    } else {
      Agnode_t* v = gvNode[i];
      out.nodes[i] = boxAround(f, ND_coord(v), ND_width(v) * kPointsPerInch, ND_height(v) * kPointsPerInch);
      out.headers[i] = out.nodes[i];
    }
  }

  for (size_t k = 0; k < graph.edges.size(); ++k) {
    EdgeLayout& el = out.edges[k];
    const Edge& e = graph.edges[k];
    if (manualLoop[k]) {
      // A loop on the composite's right border, a little below its top.
      const Box& b = out.nodes[e.from];
      double y1 = b.y + std::min(24.0, b.h / 3), y2 = y1 + 28, r = b.right();
      el.bezier = {{r, y1}, {r + 44, y1 - 8}, {r + 44, y2 + 8}, {r + 8, y2}};
      el.endArrow = true;
      el.endTip = {r, y2};
      if (!e.label.empty()) {
        el.hasLabel = true;
        el.label = {r + 40, (y1 + y2) / 2 - kLabelHeight / 2, labelWidth(e.label), kLabelHeight};
      }
      continue;
    }
    const auto& pieces = gvEdge[k];
    for (size_t piece = 0; piece < pieces.size(); ++piece) {
      const splines* spl = ED_spl(pieces[piece]);
      if (!spl) continue;
      for (int b = 0; b < spl->size; ++b) {
        const bezier& bz = spl->list[b];
        for (int p = 0; p < bz.size; ++p) {
          // Pieces (through the label, or several from dot) are joined by a straight segment
          // written as a degenerate curve.
          if (p == 0 && !el.bezier.empty()) {
            Point last = el.bezier.back(), next = f.map(bz.list[0]);
            el.bezier.push_back(last);
            el.bezier.push_back(next);
          }
          el.bezier.push_back(f.map(bz.list[p]));
        }
        if (piece == 0 && b == 0 && bz.sflag) {
          el.startArrow = true;
          el.startTip = f.map(bz.sp);
        }
        if (piece + 1 == pieces.size() && b == spl->size - 1 && bz.eflag) {
          el.endArrow = true;
          el.endTip = f.map(bz.ep);
        }
      }
    }
    if (Agnode_t* l = labelNode[k]) {
      el.hasLabel = true;
      el.label = boxAround(f, ND_coord(l), labelWidth(e.label), kLabelHeight);
    }
  }

  gvFreeLayout(gvc, g);
  agclose(g);

  // The drawing's extent: dot's box, and the hand-drawn loops and their labels that may stick
  // out of it; the side box goes to its right.
  double right = f.ox + gw, bottom = f.oy + gh;
  for (const auto& el : out.edges) {
    for (const auto& p : el.bezier) {
      right = std::max(right, p.x);
      bottom = std::max(bottom, p.y);
    }
    if (el.hasLabel) {
      right = std::max(right, el.label.right());
      bottom = std::max(bottom, el.label.bottom());
    }
  }
  if (!graph.side.empty()) {
    double w = 0, h = kPad / 2;
    for (const auto& s : graph.side) {
      w = std::max(w, nameWidth(s.heading));
      for (const auto& l : s.lines) w = std::max(w, textWidth(l, kSmallFontSize));
      h += kNameLine + kLine * s.lines.size() + 4;
    }
    out.side = {right + 24, f.oy, w * 1.1 + 2 * kPad, h + kPad / 2};
    right = out.side.right();
    bottom = std::max(bottom, out.side.bottom());
  }
  right = std::max(right, out.titleBox.right());
  out.frame.w = right + 16 - out.frame.x;
  out.frame.h = bottom + 16 - out.frame.y;
  out.width = out.frame.right() + margin;
  out.height = out.frame.bottom() + margin;
  return out;
}

}  // namespace rc::diagram
