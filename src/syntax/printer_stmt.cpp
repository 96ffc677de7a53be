// Communications and statements in the canonical printer (one line each).
#include "syntax/printer_detail.h"

namespace rc::printer_detail {

using namespace ast;

void printCommunication(std::string& out, const Communication& c, const PrintContext& ctx) {
  printName(out, c.event, ctx);
  if (c.filter) {
    out += "[| ";
    if (c.filter->hasBinder) {
      printName(out, c.filter->binder, ctx);
      out += " = from";
      if (c.filter->expr) out += " | ";
    }
    if (c.filter->expr) printExpr(out, *c.filter->expr, ctx);
    out += " |]";
  }
  switch (c.kind) {
    case CommKind::Plain: return;
    case CommKind::Input:
      out += " ? ";
      printQName(out, c.inputVar, ctx);
      return;
    case CommKind::Output:
    case CommKind::Sync:
      out += c.kind == CommKind::Output ? " ! " : " . ";
      if (c.value) printExpr(out, *c.value, ctx);
      return;
  }
}

namespace {

void printLValue(std::string& out, const LValue& l, const PrintContext& ctx) {
  printQName(out, l.base, ctx);
  for (const auto& sel : l.selectors) {
    if (sel.isField) {
      out += '.';
      printName(out, sel.field, ctx);
      continue;
    }
    out += '[';
    for (size_t i = 0; i < sel.index.size(); ++i) {
      if (i) out += ", ";
      if (sel.index[i]) printExpr(out, *sel.index[i], ctx);
    }
    out += ']';
  }
}

void printChild(std::string& out, const Stmt& s, size_t i, const PrintContext& ctx) {
  if (i < s.children.size() && s.children[i]) printStmt(out, *s.children[i], ctx);
}

}  // namespace

void printStmt(std::string& out, const Stmt& s, const PrintContext& ctx) {
  switch (s.kind) {
    case StmtKind::Seq:
      for (size_t i = 0; i < s.children.size(); ++i) {
        if (i) out += "; ";
        printChild(out, s, i, ctx);
      }
      return;
    case StmtKind::If:
      out += "if ";
      if (s.expr) printExpr(out, *s.expr, ctx);
      out += " then ";
      printChild(out, s, 0, ctx);
      if (s.children.size() > 1 && s.children[1]) {
        out += " else ";
        printChild(out, s, 1, ctx);
      }
      out += " end";
      return;
    case StmtKind::Comm:
      if (s.send) out += "send ";
      printCommunication(out, s.comm, ctx);
      return;
    case StmtKind::Skip: out += "skip"; return;
    case StmtKind::Call:
      printQName(out, s.callee, ctx);
      out += '(';
      for (size_t i = 0; i < s.args.size(); ++i) {
        if (i) out += ", ";
        if (s.args[i]) printExpr(out, *s.args[i], ctx);
      }
      out += ')';
      return;
    case StmtKind::Assign:
      printLValue(out, s.lhs, ctx);
      out += " = ";
      if (s.expr) printExpr(out, *s.expr, ctx);
      return;
    case StmtKind::Paren:
      out += '(';
      printChild(out, s, 0, ctx);
      out += ')';
      return;
    case StmtKind::Wait:
      out += "wait(";
      if (s.expr) printExpr(out, *s.expr, ctx);
      out += ')';
      return;
    case StmtKind::Reset:
      out += "# ";
      printName(out, s.clock, ctx);
      return;
    case StmtKind::Deadline:
      printChild(out, s, 0, ctx);
      out += " <{ ";
      if (s.expr) printExpr(out, *s.expr, ctx);
      out += " }";
      return;
  }
}

}  // namespace rc::printer_detail
