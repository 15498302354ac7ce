// The formula half of the parser: connectives, quantifiers, atoms, terms.
#include <algorithm>

#include "controller/golog/parser_impl.h"

namespace pegaso::golog {

namespace {

std::unique_ptr<Formula> node(Formula::Kind kind, Pos pos, std::unique_ptr<Formula> a = nullptr,
                              std::unique_ptr<Formula> b = nullptr) {
  auto f = std::make_unique<Formula>();
  f->kind = kind;
  f->pos = pos;
  f->a = std::move(a);
  f->b = std::move(b);
  return f;
}

}  // namespace

std::unique_ptr<Formula> Parser::parseSentence(int* frame_size) {
  scope_.clear();
  next_slot_ = 0;
  auto f = parseFormula();
  if (peek().kind != Tok::kEnd) expected("the end of the formula");
  *frame_size = next_slot_;
  return f;
}

// formula := or [ "->" formula ]   (lowest precedence, to the right)
std::unique_ptr<Formula> Parser::parseFormula() {
  Nest nest(this);
  auto lhs = parseOr();
  if (peek().kind != Tok::kArrow) return lhs;
  Pos pos = next().pos;
  return node(Formula::Kind::kImplies, pos, std::move(lhs), parseFormula());
}

// or := and { "|" and }; and := unary { "&" unary }.
std::unique_ptr<Formula> Parser::parseOr() {
  return parseChain(Formula::Kind::kOr, Tok::kBar, &Parser::parseAnd);
}

std::unique_ptr<Formula> Parser::parseAnd() {
  return parseChain(Formula::Kind::kAnd, Tok::kAmp, &Parser::parseUnary);
}

// operand { op operand }: one node for the whole chain, at its first operator.
std::unique_ptr<Formula> Parser::parseChain(Formula::Kind kind, Tok op,
                                            std::unique_ptr<Formula> (Parser::*operand)()) {
  auto first = (this->*operand)();
  if (peek().kind != op) return first;
  auto f = node(kind, peek().pos);
  f->ops.push_back(std::move(first));
  while (accept(op)) f->ops.push_back((this->*operand)());
  return f;
}

// "!" unary | quantifier (its body runs as far right as it can) | primary
std::unique_ptr<Formula> Parser::parseUnary() {
  const Token& t = peek();
  if (t.kind == Tok::kBang) {
    Nest nest(this);
    next();
    return node(Formula::Kind::kNot, t.pos, parseUnary());
  }
  if (t.kind == Tok::kName && (t.text == "exists" || t.text == "forall")) {
    auto f = node(t.text == "exists" ? Formula::Kind::kExists : Formula::Kind::kForall, t.pos);
    next();
    size_t mark = scopeMark();
    f->binders = parseBinders();
    expect(Tok::kColon, "':' after the variables of the quantifier");
    f->a = parseFormula();
    popScope(mark);
    depth_ -= static_cast<int>(f->binders.size());
    return f;
  }
  return parsePrimary();
}

std::unique_ptr<Formula> Parser::parsePrimary() {
  const Token& t = peek();
  if (t.kind == Tok::kLParen) {
    next();
    auto f = parseFormula();
    expect(Tok::kRParen, "')'");
    return f;
  }
  if (t.kind != Tok::kName) expected("a formula");
  if (t.text == "true" || t.text == "false") {
    next();
    return node(t.text == "true" ? Formula::Kind::kTrue : Formula::Kind::kFalse, t.pos);
  }
  if (isKeyword(t)) expected("a formula");
  if (peek(1).kind == Tok::kLParen) return parseAtom();
  // term "=" term | term "!=" term
  Term lhs = parseTerm();
  if (peek().kind != Tok::kEq && peek().kind != Tok::kNeq)
    error(peek().pos,
          "expected '(', '=' or '!=' after '" + lhs.text + "' but found " + describe(peek()));
  bool eq = next().kind == Tok::kEq;
  auto f = node(eq ? Formula::Kind::kEq : Formula::Kind::kNeq, t.pos);
  f->args.push_back(std::move(lhs));
  f->args.push_back(parseTerm());
  return f;
}

std::unique_ptr<Formula> Parser::parseAtom() {
  const Token& name = next();
  auto f = node(Formula::Kind::kFluent, name.pos);
  f->name = name.text;
  if (auto info = findFluent(name.text)) {
    if (goal_formula_ && (info->fluent == Fluent::kGoal || info->fluent == Fluent::kGoalOn))
      error(name.pos, "'" + name.text + "' cannot be used in a goal formula");
    f->fluent = info->fluent;
    f->args = parseArgs();
    checkArity(name, info->arity, f->args.size());
    return f;
  }
  for (size_t i = 0; i < pred_sigs_.size(); ++i) {
    if (pred_sigs_[i].name != name.text) continue;
    f->kind = Formula::Kind::kPred;
    f->pred = static_cast<int>(i);
    f->args = parseArgs();
    checkArity(name, pred_sigs_[i].arity, f->args.size());
    return f;
  }
  bool is_proc = std::any_of(proc_sigs_.begin(), proc_sigs_.end(),
                             [&](auto& s) { return s.name == name.text; });
  if (is_proc || findAction(name.text))
    error(name.pos, "'" + name.text + "' is " + (is_proc ? "a procedure" : "an action") +
                        ", not a fluent or predicate");
  std::vector<std::string> known;
  for (int k = 0; k <= static_cast<int>(Fluent::kGoalOn); ++k)
    known.push_back(fluentInfo(static_cast<Fluent>(k)).name);
  for (auto& s : pred_sigs_) known.push_back(s.name);
  std::string hint = closest(name.text, known);
  error(name.pos, "unknown fluent or predicate '" + name.text + "'" +
                      (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
}

std::vector<Term> Parser::parseArgs() {
  expect(Tok::kLParen, "'('");
  std::vector<Term> args;
  if (accept(Tok::kRParen)) return args;
  do args.push_back(parseTerm());
  while (accept(Tok::kComma));
  expect(Tok::kRParen, "',' or ')'");
  return args;
}

// A variable in scope (the innermost of that name), else an object of the domain.
Term Parser::parseTerm() {
  const Token& t = expectName("a variable or an object");
  Term term;
  term.text = t.text;
  term.pos = t.pos;
  for (size_t i = scope_.size(); i-- > 0;) {
    if (scope_[i].first != t.text) continue;
    term.is_var = true;
    term.value = scope_[i].second;
    return term;
  }
  auto id = domain_.find(t.text);
  if (!id) error(t.pos, "unknown variable or object '" + t.text + "'");
  term.value = *id;
  return term;
}

std::vector<Binder> Parser::parseBinders() {
  std::vector<Binder> out;
  do {
    const Token& name = expectName("a variable name");
    enter(name.pos);
    expectKeyword("in");
    const Token& sort = expectName("a sort (Payload, Land or Place)");
    Binder b;
    b.name = name.text;
    b.pos = name.pos;
    if (sort.text == "Payload") {
      b.sort = Sort::kPayload;
    } else if (sort.text == "Land") {
      b.sort = Sort::kLand;
    } else if (sort.text == "Place") {
      b.sort = Sort::kPlace;
    } else {
      error(sort.pos, "unknown sort '" + sort.text + "' (the sorts are Payload, Land, Place)");
    }
    b.slot = bind(name);
    out.push_back(std::move(b));
  } while (accept(Tok::kComma));
  return out;
}

void Parser::checkArity(const Token& name, int arity, size_t given) const {
  if (static_cast<int>(given) == arity) return;
  error(name.pos, "'" + name.text + "' takes " + std::to_string(arity) + " argument" +
                      (arity == 1 ? "" : "s") + ", not " + std::to_string(given));
}

int Parser::bind(const Token& name) {
  scope_.emplace_back(name.text, next_slot_);
  return next_slot_++;
}

}  // namespace pegaso::golog
