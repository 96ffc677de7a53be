// Diagrams of a project's elements, in the conventions of RoboTool's graphical editor.
//
// Three steps, one file each: graph.cpp builds a `Graph` (what is drawn: nodes, edges, the side
// box) from the model; layout.cpp places it with Graphviz's dot in process (`Layout`, SVG
// coordinates: y grows downwards, one unit is one pixel); svg.cpp writes the SVG from both,
// with a stable id on every state, node, transition, block and connection.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "common/xml_escape.h"
#include "sema/model.h"
#include "syntax/ast.h"

namespace rc::diagram {

enum class ElementKind { StateMachine, Operation, Controller, Module };

// An element that has a diagram.
struct Element {
  ElementKind kind = ElementKind::StateMachine;
  const ast::ContainerDecl* decl = nullptr;
  std::string qualifiedName;  // "Pkg::Stm"
  std::string fileName;       // "Pkg.Stm.svg", unique within the project
};

// Every state machine, operation definition, controller and module of the user's files (not the
// standard packages), in file and source order, including those defined inside controllers.
std::vector<Element> listElements(const sema::Model& model);
// "stm", "operation", "controller", "module".
const char* kindWord(ElementKind k);

// ---------------------------------------------------------------------------------------------
// What is drawn

enum class NodeKind {
  State,          // rounded rectangle (a cluster when composite)
  Initial,        // small filled dot
  Junction,       // small hollow circle
  Final,          // ringed dot
  Probabilistic,  // circle with a "P"
  Block,          // a machine / operation / controller / platform in a controller or module
  Port,           // an event on the boundary of the controller being drawn
};

struct Node {
  std::string id;                  // "state:Pkg::Stm::S::T", "node:Pkg::Stm::i0", "block:…"
  NodeKind kind = NodeKind::State;
  std::string name;                // shown in bold (states, blocks, ports)
  std::vector<std::string> lines;  // under the name: entry/during/exit actions, a block's kind
  std::string tooltip;             // full text of elided lines ("" when nothing was elided)
  int parent = -1;                 // index of the enclosing composite state, -1 at the top
  bool composite = false;          // has child nodes: drawn around them
};

struct Edge {
  std::string id;         // "transition:Pkg::Stm::t3", "connection:Pkg::Ctrl::c0"
  int from = -1, to = -1;  // node indices
  std::string label;      // short, one line
  std::string fullLabel;  // the whole text (tooltip)
  bool dashed = false;         // asynchronous connection
  bool bidirectional = false;  // arrowheads at both ends
};

struct SideSection {
  std::string heading;             // "var", "const", "clock", "event", "interfaces", …
  std::vector<std::string> lines;
};

struct Graph {
  std::string id;     // "stm:Pkg::Stm"
  std::string title;  // "stm Stm"
  std::vector<Node> nodes;
  std::vector<Edge> edges;
  std::vector<SideSection> side;
};

// Composite states are drawn around their children down to this depth; a composite deeper
// than that is drawn as a plain state with a line saying what it holds. Graphviz's time on
// nested clusters grows much faster than their depth (45 levels: 12 s, 60: minutes), and no
// one reads a picture 16 levels deep.
inline constexpr int kMaxDrawnNesting = 16;

Graph buildGraph(const sema::Model& model, const Element& element);

// ---------------------------------------------------------------------------------------------
// Where it is drawn (pixels, origin top left)

struct Point {
  double x = 0, y = 0;
};
struct Box {
  double x = 0, y = 0, w = 0, h = 0;  // top-left corner and size
  double right() const { return x + w; }
  double bottom() const { return y + h; }
};

struct EdgeLayout {
  std::vector<Point> bezier;  // cubic Bézier: p0, (c1, c2, p)… ; empty when dot gave no route
  bool startArrow = false, endArrow = false;
  Point startTip, endTip;     // arrowhead tips (when the arrow is there)
  bool hasLabel = false;
  Box label;                  // the label's box
  // The path's two ends: the arrow tips where there are arrows, else the Bézier ends.
  Point start() const;
  Point end() const;
};

struct Layout {
  double width = 0, height = 0;  // the viewBox is 0 0 width height
  Box frame;                     // the element's own frame, title at its top
  Box titleBox;
  std::vector<Box> nodes;        // per Graph node; composite: the area drawn around children
  std::vector<Box> headers;      // per Graph node: name and actions area (states, blocks)
  std::vector<EdgeLayout> edges; // per Graph edge
  Box side;                      // the side box (w = 0 when there is nothing to list)
  std::string error;             // not empty when Graphviz could not lay the graph out
  bool tooLarge = false;         // the error is kMaxDrawnItems: the element was not laid out
};

// The most nodes and edges one picture lays out. Graphviz's time and memory grow much faster
// than the graph (a ring of 8,000 states: 5 s; of 40,000: out of memory past 2 GiB after three
// minutes, then a crash); a larger element is not drawn, with an error saying so.
inline constexpr size_t kMaxDrawnItems = 10000;

Layout layoutGraph(const Graph& graph);

// ---------------------------------------------------------------------------------------------
// SVG

std::string renderSvg(const Graph& graph, const Layout& layout);

// ---------------------------------------------------------------------------------------------
// Text helpers shared by the three steps

inline constexpr double kFontSize = 12;       // names, labels
inline constexpr double kSmallFontSize = 11;  // actions, side box
inline constexpr size_t kMaxLabelChars = 40;  // longer labels are elided with …

// Estimated width in pixels of `text` at `fontSize` (about 7 px a character at 12 px).
double textWidth(std::string_view text, double fontSize = kFontSize);
// `text` cut to at most `maxChars` characters (UTF-8 aware), ending with … when cut.
std::string elide(std::string_view text, size_t maxChars = kMaxLabelChars);
// `text` with & < > " ' escaped for XML (common/xml_escape.h).
using ::rc::xmlEscape;

}  // namespace rc::diagram
