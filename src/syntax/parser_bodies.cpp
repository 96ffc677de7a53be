// Bodies of containers (interfaces, platforms, controllers, machines, operations, states,
// modules) and the members only they hold: nodes, transitions, state actions (language.md §5, §6).
#include <fmt/format.h>

#include "syntax/parser_internal.h"

namespace rc::detail {

namespace {

template <class T> std::unique_ptr<T> makeItem(uint32_t begin, FileId file) {
  auto item = std::make_unique<T>();
  item->range = SourceRange{file, begin, begin};
  return item;
}

using BodyKind = Parser::BodyKind;

bool isNodeKeyword(TK k) {
  return k == TK::KwInitial || k == TK::KwJunction || k == TK::KwFinal || k == TK::KwProbabilistic ||
         k == TK::KwState || k == TK::KwTransition;
}

bool isInterfaceRefKeyword(TK k) { return k == TK::KwUses || k == TK::KwProvides || k == TK::KwRequires; }

// Which member keywords each body accepts (language.md §5–§6).
bool memberAllowed(BodyKind body, TK k) {
  bool varOrEvent = k == TK::KwVar || k == TK::KwConst || k == TK::KwEvent || k == TK::KwBroadcast;
  switch (body) {
    case BodyKind::Interface: return varOrEvent || k == TK::KwClock;
    case BodyKind::Platform: return varOrEvent || isInterfaceRefKeyword(k);
    case BodyKind::Controller:
      return varOrEvent || isInterfaceRefKeyword(k) || k == TK::KwOperation || k == TK::KwOpref ||
             k == TK::KwStm || k == TK::KwSref || k == TK::KwConnection;
    case BodyKind::StateMachine:
      return varOrEvent || isInterfaceRefKeyword(k) || k == TK::KwClock || isNodeKeyword(k);
    case BodyKind::Operation:
      return varOrEvent || isInterfaceRefKeyword(k) || k == TK::KwClock || isNodeKeyword(k) ||
             k == TK::KwTerminates || k == TK::KwPrecondition || k == TK::KwPostcondition;
    case BodyKind::State:
      return isNodeKeyword(k) || k == TK::KwEntry || k == TK::KwDuring || k == TK::KwExit;
    case BodyKind::Module:
      return k == TK::KwRobotic || k == TK::KwRref || k == TK::KwController || k == TK::KwCref ||
             k == TK::KwStm || k == TK::KwSref || k == TK::KwConnection;
  }
  return false;
}

bool opSigAllowed(BodyKind body) { return body == BodyKind::Interface || body == BodyKind::Platform; }

const char* bodyMembers(BodyKind body) {
  switch (body) {
    case BodyKind::Interface: return "an event, a variable, a clock, an operation signature or '}'";
    case BodyKind::Platform: return "'uses', 'provides', 'requires', an event, a variable, an operation signature or '}'";
    case BodyKind::Controller: return "a state machine, an operation, a connection, an event, a variable, 'uses'/'requires' or '}'";
    case BodyKind::StateMachine:
    case BodyKind::Operation: return "a node ('state', 'initial', …), a transition, a declaration or '}'";
    case BodyKind::State: return "'entry', 'during', 'exit', a node, a transition or '}'";
    case BodyKind::Module: return "a robotic platform, a controller, a reference ('rref', 'cref') or a connection, or '}'";
  }
  return "a member";
}

}  // namespace

void Parser::parseBody(BodyKind body, std::vector<ast::ItemPtr>& items, std::string_view owner) {
  DepthGuard guard(*this);
  if (!guard) {
    // Step over the whole body without looking inside it.
    if (accept(TK::LBrace)) {
      skipUntil([] { return false; }, Closer::Brace);
      accept(TK::RBrace);
    }
    return;
  }
  if (!expect(TK::LBrace, [&] { return fmt::format("'{{' to open the body of {}", owner); })) return;
  uint32_t open = prevEnd_ - 1;
  auto atBodyMemberStart = [&] {
    return atMemberStart() || (opSigAllowed(body) && at(TK::Ident) && kind(1) == TK::LParen);
  };
  while (!at(TK::RBrace) && !atEof()) {
    size_t before = pos_;
    recovered();
    if (atMemberStart() && !memberAllowed(body, kind())) {
      // A declaration that only fits further out: most likely this body's '}' is missing.
      if (atTopItemStart() || (body == BodyKind::State && memberAllowed(BodyKind::Controller, kind()))) {
        if (Diagnostic* d = error(code::kExpected, rangeOf(peek()),
                                  fmt::format("expected '}}' to close {} before {}", owner,
                                              describeCurrent())))
          d->notes.push_back({SourceRange{file_, open, open + 1}, fmt::format("{} opens here", owner)});
        recovered();
        return;
      }
      errorHere(code::kUnexpected,
                fmt::format("{} cannot appear in {}; expected {}", describeCurrent(), owner, bodyMembers(body)));
      advance();
    } else if (atBodyMemberStart()) {
      auto item = parseMember(body, owner);
      if (item) items.push_back(std::move(item));
    } else if (atTopItemStart()) {
      if (Diagnostic* d = error(code::kExpected, rangeOf(peek()),
                                fmt::format("expected '}}' to close {} before {}", owner, describeCurrent())))
        d->notes.push_back({SourceRange{file_, open, open + 1}, fmt::format("{} opens here", owner)});
      recovered();
      return;
    } else {
      expectedHere(bodyMembers(body));
    }
    if (panicking()) skipUntil(atBodyMemberStart, Closer::Brace);
    if (pos_ == before) advance();
  }
  if (!expect(TK::RBrace, [&] { return fmt::format("'}}' to close {}", owner); })) recovered();
}

ast::ItemPtr Parser::parseMember(BodyKind body, std::string_view owner) {
  switch (kind()) {
    case TK::KwVar:
    case TK::KwConst: return parseVarList();
    case TK::KwEvent:
    case TK::KwBroadcast: return parseEvent();
    case TK::KwClock: return parseClock();
    case TK::KwUses:
    case TK::KwProvides:
    case TK::KwRequires: return parseInterfaceRef();
    case TK::KwSref:
    case TK::KwCref:
    case TK::KwRref:
    case TK::KwOpref: return parseReference();
    case TK::KwConnection: return parseConnection();
    case TK::KwOperation: return parseOperationDef();
    case TK::KwStm: return parseStateMachine();
    case TK::KwController: return parseController();
    case TK::KwRobotic: return parseRoboticPlatform();
    case TK::KwInitial:
    case TK::KwJunction:
    case TK::KwFinal:
    case TK::KwProbabilistic: return parseNode();
    case TK::KwState: return parseState();
    case TK::KwTransition: return parseTransition();
    case TK::KwEntry:
    case TK::KwDuring:
    case TK::KwExit: return parseStateAction();
    case TK::KwTerminates: {
      auto t = makeItem<ast::TerminatesItem>(startOffset(), file_);
      advance();
      t->range = rangeFrom(t->range.begin);
      return t;
    }
    case TK::KwPrecondition:
    case TK::KwPostcondition: return parseCondition();
    case TK::Ident:
      if (opSigAllowed(body)) return parseOpSig();
      [[fallthrough]];
    default:
      expectedHere([&] { return fmt::format("{} in {}", bodyMembers(body), owner); });
      return nullptr;
  }
}

ast::ItemPtr Parser::parseNode() {
  ast::ItemKind k = at(TK::KwInitial)    ? ast::ItemKind::Initial
                    : at(TK::KwJunction) ? ast::ItemKind::Junction
                    : at(TK::KwFinal)    ? ast::ItemKind::Final
                                         : ast::ItemKind::Probabilistic;
  auto node = std::make_unique<ast::NodeDecl>(k);
  uint32_t begin = startOffset();
  std::string word(text(advance()));
  if (!parseName(node->name, [&] { return fmt::format("a name after '{}'", word); })) return nullptr;
  node->range = rangeFrom(begin);
  return node;
}

ast::ItemPtr Parser::parseState() {
  auto st = makeItem<ast::StateDecl>(startOffset(), file_);
  advance();
  if (!parseName(st->name, "a state name after 'state'")) return nullptr;
  parseBody(BodyKind::State, st->items, fmt::format("state '{}'", st->name.text));
  st->range = rangeFrom(st->range.begin);
  return st;
}

ast::ItemPtr Parser::parseStateAction() {
  auto act = makeItem<ast::StateAction>(startOffset(), file_);
  act->actionKind = at(TK::KwEntry) ? ast::ActionKind::Entry
                    : at(TK::KwDuring) ? ast::ActionKind::During
                                       : ast::ActionKind::Exit;
  std::string word(text(advance()));
  act->body = parseStatement();
  if (!act->body) return nullptr;
  if (!at(TK::RBrace) && !atMemberStart() && !atEof()) {
    errorHere(code::kExpected,
              fmt::format("unexpected {} after the {} action; statements are separated by ';'",
                          describeCurrent(), word));
    return nullptr;
  }
  act->range = rangeFrom(act->range.begin);
  return act;
}

// transition t { from A to B (trigger C | probability e)? (# C)* (<{ e })? (condition e)? (action S)? }
ast::ItemPtr Parser::parseTransition() {
  auto tr = makeItem<ast::TransitionDecl>(startOffset(), file_);
  advance();
  if (!parseName(tr->name, "a transition name after 'transition'")) return nullptr;
  std::string name = tr->name.text;
  if (!expect(TK::LBrace, [&] { return fmt::format("'{{' after 'transition {}'", name); })) return nullptr;
  bool ok = expect(TK::KwFrom, [&] { return fmt::format("'from' at the start of transition '{}'", name); }) &&
            parseName(tr->from, [&] { return fmt::format("the source state after 'from' in transition '{}'", name); }) &&
            expect(TK::KwTo, [&] { return fmt::format("'to' after the source state of transition '{}'", name); }) &&
            parseName(tr->to, [&] { return fmt::format("the target state after 'to' in transition '{}'", name); });
  if (!ok) skipUntil([&] { return atClauseKeyword() || atMemberStart(); }, Closer::Brace);

  // The clauses must come in this order; each may appear once (resets any number of times).
  enum Rank { kNone = 0, kTrigger = 1, kReset = 2, kDeadline = 3, kCondition = 4, kAction = 5 };
  static constexpr const char* kClauseName[] = {"", "trigger", "reset '#'", "deadline '<{'", "condition", "action"};
  int last = kNone;
  const char* lastWord = "";
  while (!at(TK::RBrace) && !atEof()) {
    size_t before = pos_;
    recovered();
    int rank = kNone;
    const char* word = "";
    switch (kind()) {
      case TK::KwTrigger: rank = kTrigger; word = "trigger"; break;
      case TK::KwProbability: rank = kTrigger; word = "probability"; break;
      case TK::Hash: rank = kReset; word = "#"; break;
      case TK::LtLBrace: rank = kDeadline; word = "<{"; break;
      case TK::KwCondition: rank = kCondition; word = "condition"; break;
      case TK::KwAction: rank = kAction; word = "action"; break;
      default: break;
    }
    if (rank == kNone) {
      if (atMemberStart() || atTopItemStart()) break;  // missing '}': reported below
      expectedHere([&] { return fmt::format("a clause ('trigger', '#', '<{{', 'condition', 'action') or '}}' in transition '{}'",
                               name); });
    } else {
      SourceRange kwRange = rangeOf(peek());
      if (rank < last || (rank == last && rank != kReset)) {
        error(code::kClauseOrder, kwRange,
              rank == last
                  ? fmt::format("transition '{}' has a second {} clause", name, kClauseName[rank])
                  : fmt::format("in transition '{}' the '{}' clause must come before '{}' (order: "
                                "from, to, trigger or probability, #, <{{, condition, action)",
                                name, word, lastWord));
        recovered();  // the clause itself may be fine: parse it and report its own errors
      }
      last = rank;
      lastWord = word;
      advance();
      switch (rank) {
        case kTrigger:
          if (word[0] == 't') {
            if (atClauseKeyword() || at(TK::RBrace)) {
              tr->emptyTrigger = true;
              warning(code::kEmptyTrigger, SourceRange{file_, kwRange.begin, kwRange.end},
                      fmt::format("bare 'trigger' with no event in transition '{}' is legacy syntax "
                                  "and means no trigger; remove it",
                                  name));
            } else {
              ast::Communication c;
              if (parseCommunication(c, true)) tr->trigger = std::move(c);
            }
          } else {
            tr->probability = parseExpr();
          }
          break;
        case kReset: {
          ast::Name clock;
          if (parseName(clock, [&] { return fmt::format("a clock name after '#' in transition '{}'", name); }))
            tr->resets.push_back(std::move(clock));
          break;
        }
        case kDeadline:
          tr->deadline = parseExpr();
          if (tr->deadline) expect(TK::RBrace, "'}' to close the deadline '<{ … }'");
          break;
        case kCondition:
          if (accept(TK::KwElse)) tr->conditionElse = true;
          else tr->condition = parseExpr();
          break;
        case kAction:
          tr->action = parseStatement();
          break;
      }
      if (!panicking() && !at(TK::RBrace) && !atClauseKeyword() && !atMemberStart() && !atEof()) {
        expectedHere([&] { return fmt::format("the next clause or '}}' after the {} clause of transition '{}'",
                                 kClauseName[rank], name); });
      }
    }
    if (panicking()) skipUntil([&] { return atClauseKeyword() || atMemberStart(); }, Closer::Brace);
    if (pos_ == before) advance();
  }
  recovered();
  if (!expect(TK::RBrace, [&] { return fmt::format("'}}' to close transition '{}'", name); })) recovered();
  tr->range = rangeFrom(tr->range.begin);
  return tr;
}

}  // namespace rc::detail
