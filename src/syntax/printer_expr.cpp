// Types and expressions in the canonical printer (one line each, single spaces around binary
// operators, none inside plain brackets).
#include "syntax/printer_detail.h"

namespace rc::printer_detail {

namespace {

using namespace ast;

const char* binaryOpText(BinaryOp op) {
  switch (op) {
    case BinaryOp::Iff: return "iff";
    case BinaryOp::Implies: return "=>";
    case BinaryOp::Or: return "\\/";
    case BinaryOp::And: return "/\\";
    case BinaryOp::Eq: return "==";
    case BinaryOp::Neq: return "!=";
    case BinaryOp::Lt: return "<";
    case BinaryOp::Le: return "<=";
    case BinaryOp::Gt: return ">";
    case BinaryOp::Ge: return ">=";
    case BinaryOp::In: return "in";
    case BinaryOp::Plus: return "+";
    case BinaryOp::Minus: return "-";
    case BinaryOp::Mul: return "*";
    case BinaryOp::Div: return "/";
    case BinaryOp::Mod: return "%";
    case BinaryOp::Cat: return "cat";
    case BinaryOp::Caret: return "^";
  }
  return "?";
}

const char* quantifierText(QuantKind q) {
  switch (q) {
    case QuantKind::Forall: return "forall";
    case QuantKind::Exists: return "exists";
    case QuantKind::Exists1: return "exists1";
  }
  return "?";
}

// A string literal without its source spelling (a tree built by hand): double quotes, escapes.
void printStringValue(std::string& out, const std::string& value) {
  out += '"';
  for (char c : value) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default: out += c;
    }
  }
  out += '"';
}

class ExprPrinter {
 public:
  ExprPrinter(std::string& out, const PrintContext& ctx) : out_(out), ctx_(ctx) {}

  void expr(const Expr* e) {
    if (!e) return;  // only where the AST allows null; callers skip the surrounding syntax
    switch (e->kind) {
      case ExprKind::IntLit:
      case ExprKind::RealLit: out_ += e->text; return;
      case ExprKind::StringLit:
        if (!e->raw.empty())
          out_ += e->raw;
        else
          printStringValue(out_, e->text);
        return;
      case ExprKind::BoolLit: out_ += e->boolValue ? "true" : "false"; return;
      case ExprKind::NameRef:
      case ExprKind::EnumLit: printQName(out_, e->name, ctx_); return;
      case ExprKind::Unary: unary(*e); return;
      case ExprKind::Binary:
        expr(op(*e, 0));
        out_ += ' ';
        out_ += binaryOpText(e->bop);
        out_ += ' ';
        expr(op(*e, 1));
        return;
      case ExprKind::Quantifier: binderForm(quantifierText(e->quant), *e); return;
      case ExprKind::Lambda: binderForm("lambda", *e); return;
      case ExprKind::Definite: binderForm("the", *e); return;
      case ExprKind::Let: let(*e); return;
      case ExprKind::IfExpr:
        out_ += "if ";
        expr(op(*e, 0));
        out_ += " then ";
        expr(op(*e, 1));
        out_ += " else ";
        expr(op(*e, 2));
        out_ += " end";
        return;
      case ExprKind::Cast:
      case ExprKind::TypeTest:
        expr(op(*e, 0));
        out_ += e->kind == ExprKind::Cast ? " as " : " is ";
        if (e->type) printType(out_, *e->type, ctx_);
        return;
      case ExprKind::Field:
        expr(op(*e, 0));
        out_ += '.';
        printName(out_, e->field, ctx_);
        return;
      case ExprKind::Index:
        expr(op(*e, 0));
        list("[", *e, 1, "]");
        return;
      case ExprKind::Call:
        expr(op(*e, 0));
        list("(", *e, 1, ")");
        return;
      case ExprKind::RecordLit: record(*e); return;
      case ExprKind::Tuple: list("(| ", *e, 0, " |)"); return;
      case ExprKind::Interval:
        out_ += e->leftClosed ? '[' : '(';
        expr(op(*e, 0));
        out_ += ", ";
        expr(op(*e, 1));
        out_ += e->rightClosed ? ']' : ')';
        return;
      case ExprKind::Paren: list("(", *e, 0, ")"); return;
      case ExprKind::SeqLit: sequence(*e); return;
      case ExprKind::SetLit: list("{", *e, 0, "}"); return;
      case ExprKind::SetRange:
        out_ += '{';
        expr(op(*e, 0));
        out_ += " to ";
        expr(op(*e, 1));
        out_ += '}';
        return;
      case ExprKind::Comprehension: comprehension(*e); return;
      case ExprKind::VectorLit: list("[| ", *e, 0, " |]"); return;
      case ExprKind::MatrixLit: matrix(*e); return;
      case ExprKind::Inverse: list("inverse(", *e, 0, ")"); return;
      case ExprKind::Transpose: list("transpose(", *e, 0, ")"); return;
      case ExprKind::Since:
      case ExprKind::SinceEntry:
        out_ += e->kind == ExprKind::Since ? "since(" : "sinceEntry(";
        printQName(out_, e->name, ctx_);
        out_ += ')';
        return;
      case ExprKind::Result: out_ += "result"; return;
      case ExprKind::From: out_ += "from"; return;
      case ExprKind::To: out_ += "to"; return;
    }
  }

 private:
  static const Expr* op(const Expr& e, size_t i) { return i < e.ops.size() ? e.ops[i].get() : nullptr; }

  void unary(const Expr& e) {
    if (e.uop == UnaryOp::Not) {
      out_ += "not ";
      expr(op(e, 0));
      return;
    }
    out_ += '-';
    // `- -x` and `- -1`: keep the two minus signs apart.
    size_t at = out_.size();
    expr(op(e, 0));
    if (at < out_.size() && out_[at] == '-') out_.insert(at, 1, ' ');
  }

  // `open ops[from], ops[from+1], … close`
  void list(const char* open, const Expr& e, size_t from, const char* close) {
    out_ += open;
    for (size_t i = from; i < e.ops.size(); ++i) {
      if (i > from) out_ += ", ";
      expr(e.ops[i].get());
    }
    out_ += close;
  }

  void binders(const Expr& e) {
    for (size_t i = 0; i < e.binders.size(); ++i) {
      if (i) out_ += ", ";
      printName(out_, e.binders[i].name, ctx_);
      out_ += " : ";
      if (e.binders[i].type) printType(out_, *e.binders[i].type, ctx_);
    }
  }

  // `kw x : T, y : U | P @ body`
  void binderForm(const char* keyword, const Expr& e) {
    out_ += keyword;
    out_ += ' ';
    binders(e);
    if (op(e, 0)) {
      out_ += " | ";
      expr(op(e, 0));
    }
    out_ += " @ ";
    expr(op(e, 1));
  }

  void let(const Expr& e) {
    out_ += "let ";
    for (size_t i = 0; i < e.lets.size(); ++i) {
      if (i) out_ += ", ";
      printName(out_, e.lets[i].name, ctx_);
      out_ += " == ";
      expr(e.lets[i].value.get());
    }
    out_ += " @ ";
    expr(op(e, 0));
  }

  void record(const Expr& e) {
    printQName(out_, e.name, ctx_);
    out_ += "(| ";
    for (size_t i = 0; i < e.fields.size(); ++i) {
      if (i) out_ += ", ";
      printName(out_, e.fields[i], ctx_);
      out_ += " = ";
      expr(op(e, i));
    }
    out_ += " |)";
  }

  // `<a, b>`; a first element starting with `{` would glue into the deadline token `<{`.
  void sequence(const Expr& e) {
    out_ += '<';
    size_t at = out_.size();
    for (size_t i = 0; i < e.ops.size(); ++i) {
      if (i) out_ += ", ";
      expr(e.ops[i].get());
    }
    if (at < out_.size() && out_[at] == '{') out_.insert(at, 1, ' ');
    out_ += '>';
  }

  void comprehension(const Expr& e) {
    out_ += '{';
    binders(e);
    if (op(e, 0)) {
      out_ += " | ";
      expr(op(e, 0));
    }
    if (op(e, 1)) {
      out_ += " @ ";
      expr(op(e, 1));
    }
    out_ += '}';
  }

  void matrix(const Expr& e) {
    out_ += "[| ";
    const size_t cols = e.cols ? e.cols : e.ops.size();
    for (size_t i = 0; i < e.ops.size(); ++i) {
      if (i) out_ += i % cols == 0 ? "; " : ", ";
      expr(e.ops[i].get());
    }
    out_ += " |]";
  }

  std::string& out_;
  const PrintContext& ctx_;
};

}  // namespace

void printType(std::string& out, const TypeExpr& t, const PrintContext& ctx) {
  auto arg = [&](size_t i) {
    if (i < t.args.size() && t.args[i]) printType(out, *t.args[i], ctx);
  };
  auto dim = [&](size_t i) {
    if (i < t.dims.size() && t.dims[i]) printExpr(out, *t.dims[i], ctx);
  };
  switch (t.kind) {
    case TypeExprKind::Named: printQName(out, t.name, ctx); return;
    case TypeExprKind::Set: out += "Set("; arg(0); out += ')'; return;
    case TypeExprKind::Seq: out += "Seq("; arg(0); out += ')'; return;
    case TypeExprKind::TypeVar:
      out += '?';
      printQName(out, t.name, ctx);
      return;
    case TypeExprKind::Product:
    case TypeExprKind::Function:
    case TypeExprKind::Relation: {
      const char* sep = t.kind == TypeExprKind::Product    ? " * "
                        : t.kind == TypeExprKind::Function ? " -> "
                                                           : " <-> ";
      for (size_t i = 0; i < t.args.size(); ++i) {
        if (i) out += sep;
        arg(i);
      }
      return;
    }
    case TypeExprKind::Vector:
      out += "vector(";
      arg(0);
      out += ", ";
      dim(0);
      out += ')';
      return;
    case TypeExprKind::Matrix:
      out += "matrix(";
      arg(0);
      out += ", ";
      dim(0);
      out += ", ";
      dim(1);
      out += ')';
      return;
    case TypeExprKind::Paren: out += '('; arg(0); out += ')'; return;
  }
}

void printExpr(std::string& out, const Expr& e, const PrintContext& ctx) {
  ExprPrinter(out, ctx).expr(&e);
}

}  // namespace rc::printer_detail
