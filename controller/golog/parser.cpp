#include "controller/golog/parser.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "controller/golog/check.h"
#include "controller/golog/error.h"
#include "controller/golog/parser_impl.h"
#include "reasoning/error.h"

namespace pegaso::golog {

namespace {

constexpr const char* kKeywords[] = {"proc",   "pred", "end",   "pi",      "in",  "if",
                                     "then",   "else", "while", "do",      "nil", "exists",
                                     "forall", "true", "false", "fallback"};

// One step, or the sequence of two or more: a; b; c.
std::unique_ptr<Program> sequence(std::vector<std::unique_ptr<Program>> steps) {
  if (steps.size() == 1) return std::move(steps[0]);
  auto seq = std::make_unique<Program>();
  seq->kind = Program::Kind::kSeq;
  seq->pos = steps[0]->pos;
  seq->kids = std::move(steps);
  return seq;
}

}  // namespace

Parser::Parser(std::string_view text, const Domain& d, std::string file, Pos origin, Library* lib,
               bool goal_formula)
    : toks_(lex(text, file, origin)),
      domain_(d),
      file_(std::move(file)),
      lib_(lib),
      goal_formula_(goal_formula) {}

// ---- tokens ----

const Token& Parser::peek(size_t ahead) const {
  return toks_[std::min(at_ + ahead, toks_.size() - 1)];
}

const Token& Parser::next() {
  const Token& t = peek();
  if (at_ + 1 < toks_.size()) ++at_;
  return t;
}

bool Parser::accept(Tok kind) {
  if (peek().kind != kind) return false;
  next();
  return true;
}

bool Parser::acceptKeyword(const char* word) {
  if (peek().kind != Tok::kName || peek().text != word) return false;
  next();
  return true;
}

const Token& Parser::expect(Tok kind, const char* what) {
  if (peek().kind != kind) expected(what);
  return next();
}

void Parser::expectKeyword(const char* word) {
  if (!acceptKeyword(word)) expected((std::string("'") + word + "'").c_str());
}

const Token& Parser::expectName(const char* what) {
  if (peek().kind != Tok::kName || isKeyword(peek())) expected(what);
  return next();
}

bool Parser::isKeyword(const Token& t) {
  if (t.kind != Tok::kName) return false;
  return std::any_of(std::begin(kKeywords), std::end(kKeywords),
                     [&](const char* k) { return t.text == k; });
}

void Parser::error(Pos pos, const std::string& message) const { fail(file_, pos, message); }

void Parser::expected(const char* what) const {
  error(peek().pos, std::string("expected ") + what + " but found " + describe(peek()));
}

void Parser::enter(Pos pos) {
  if (++depth_ > kMaxNesting) error(pos, "nesting deeper than " + std::to_string(kMaxNesting));
}

Parser::Nest::Nest(Parser* p) : p_(p) { p_->enter(p_->peek().pos); }

// ---- definitions ----

// Records the name and arity of every definition first, so that a call may
// come before the definition it names.
void Parser::prescan() {
  for (size_t i = 0; i + 2 < toks_.size(); ++i) {
    const Token& kw = toks_[i];
    if (kw.kind != Tok::kName || (kw.text != "proc" && kw.text != "pred")) continue;
    if (toks_[i + 1].kind != Tok::kName || toks_[i + 2].kind != Tok::kLParen) continue;
    // The text after "(" is ")" or "name {, name} )" in a well-formed header.
    size_t j = i + 3;
    int arity = 0;
    bool ok = true;
    if (toks_[j].kind != Tok::kRParen) {
      for (;;) {
        if (toks_[j].kind != Tok::kName) {
          ok = false;
          break;
        }
        ++arity;
        if (toks_[++j].kind == Tok::kRParen) break;
        if (toks_[j].kind != Tok::kComma) {
          ok = false;
          break;
        }
        ++j;
      }
    }
    if (!ok) continue;
    auto& sigs = kw.text == "proc" ? proc_sigs_ : pred_sigs_;
    const std::string& name = toks_[i + 1].text;
    if (std::none_of(sigs.begin(), sigs.end(), [&](auto& s) { return s.name == name; }))
      sigs.push_back({name, arity, toks_[i + 1].pos});
  }
}

void Parser::parseFile() {
  prescan();
  for (auto& s : proc_sigs_) lib_->procs().push_back(Proc{s.name, s.pos, {}, 0, nullptr, false});
  for (auto& s : pred_sigs_) lib_->preds().push_back(Pred{s.name, s.pos, {}, 0, nullptr});
  while (peek().kind != Tok::kEnd) {
    if (peek().kind == Tok::kName && peek().text == "fallback") {
      const Pos at = next().pos;
      if (peek().kind != Tok::kName || peek().text != "proc") expected("'proc' after 'fallback'");
      Proc& proc = parseProc();
      if (!proc.params.empty())
        error(at, "procedure '" + proc.name + "' has parameters; only a task can be a fallback");
      proc.fallback = true;
    } else if (peek().kind == Tok::kName && peek().text == "proc") {
      parseProc();
    } else if (peek().kind == Tok::kName && peek().text == "pred") {
      parsePred();
    } else {
      expected("'proc' or 'pred'");
    }
  }
}

// "proc|pred name(params)": the index of the definition, its parameters
// bound to the first slots of a fresh frame.
int Parser::parseHeader(bool proc, std::vector<std::string>* params) {
  next();  // proc | pred
  const char* what = proc ? "procedure" : "predicate";
  const Token& name = expectName(proc ? "a procedure name" : "a predicate name");
  if (proc ? findAction(name.text).has_value() : findFluent(name.text).has_value())
    error(name.pos, "'" + name.text + "' is " + (proc ? "an action" : "a built-in fluent") +
                        "; a " + what + " cannot redefine it");
  const auto& sigs = proc ? proc_sigs_ : pred_sigs_;
  int index = -1;
  for (size_t i = 0; i < sigs.size() && index < 0; ++i) {
    if (sigs[i].name != name.text) continue;
    if (sigs[i].pos.line != name.pos.line || sigs[i].pos.column != name.pos.column)
      error(name.pos, std::string(what) + " '" + name.text + "' is defined twice (first at " +
                          std::to_string(sigs[i].pos.line) + ":" +
                          std::to_string(sigs[i].pos.column) + ")");
    index = static_cast<int>(i);
  }
  scope_.clear();
  next_slot_ = 0;
  *params = parseParams();
  if (index < 0) error(name.pos, std::string("malformed ") + what + " '" + name.text + "'");
  return index;
}

std::vector<std::string> Parser::parseParams() {
  expect(Tok::kLParen, "'('");
  std::vector<std::string> params;
  if (!accept(Tok::kRParen)) {
    do {
      const Token& p = expectName("a parameter name");
      for (auto& [name, slot] : scope_)
        if (name == p.text) error(p.pos, "parameter '" + p.text + "' appears twice");
      bind(p);
      params.push_back(p.text);
    } while (accept(Tok::kComma));
    expect(Tok::kRParen, "',' or ')'");
  }
  return params;
}

Proc& Parser::parseProc() {
  std::vector<std::string> params;
  Proc& proc = lib_->procs()[parseHeader(true, &params)];
  proc.params = std::move(params);
  proc.body = parseProgram();
  expectKeyword("end");
  proc.frame_size = next_slot_;
  return proc;
}

void Parser::parsePred() {
  std::vector<std::string> params;
  Pred& pred = lib_->preds()[parseHeader(false, &params)];
  pred.params = std::move(params);
  expect(Tok::kAssign, "':='");
  pred.body = parseFormula();
  expect(Tok::kDot, "'.' at the end of the predicate");
  pred.frame_size = next_slot_;
}

// ---- programs ----

std::unique_ptr<Program> Parser::parseProgram() {
  Nest nest(this);
  std::vector<std::unique_ptr<Program>> steps;
  steps.push_back(parseStep());
  while (accept(Tok::kSemi)) steps.push_back(parseStep());
  return sequence(std::move(steps));
}

std::unique_ptr<Program> Parser::parseStep() {
  const Token& t = peek();
  auto p = std::make_unique<Program>();
  p->pos = t.pos;
  if (t.kind == Tok::kQuestion) {
    next();
    expect(Tok::kLParen, "'(' after '?'");
    p->kind = Program::Kind::kTest;
    p->cond = parseFormula();
    expect(Tok::kRParen, "')' closing the test");
    return p;
  }
  if (t.kind == Tok::kLParen) return parseParenthesised();
  if (t.kind != Tok::kName) expected("a step");
  if (t.text == "nil") {
    next();
    return p;
  }
  if (t.text == "pi") return parsePi();
  if (t.text == "if" || t.text == "while") {
    bool loop = t.text == "while";
    next();
    p->kind = loop ? Program::Kind::kWhile : Program::Kind::kIf;
    p->cond = parseFormula();
    expectKeyword(loop ? "do" : "then");
    p->kids.push_back(parseProgram());
    if (!loop && acceptKeyword("else")) p->kids.push_back(parseProgram());
    expectKeyword("end");
    return p;
  }
  if (isKeyword(t)) expected("a step");
  return parseCall();
}

// "(" program { "|" program } ")" [ "*" ]: a choice, a group, an iteration.
std::unique_ptr<Program> Parser::parseParenthesised() {
  Pos pos = next().pos;
  std::vector<std::unique_ptr<Program>> alts;
  alts.push_back(parseProgram());
  while (accept(Tok::kBar)) alts.push_back(parseProgram());
  expect(Tok::kRParen, "';', '|' or ')'");
  std::unique_ptr<Program> p;
  if (alts.size() == 1) {
    p = std::move(alts[0]);
  } else {
    p = std::make_unique<Program>();
    p->kind = Program::Kind::kChoice;
    p->pos = pos;
    p->kids = std::move(alts);
  }
  if (!accept(Tok::kStar)) return p;
  auto star = std::make_unique<Program>();
  star->kind = Program::Kind::kStar;
  star->pos = pos;
  star->kids.push_back(std::move(p));
  return star;
}

// "pi" binders ":" program: the scope runs to the end of the enclosing program.
std::unique_ptr<Program> Parser::parsePi() {
  auto p = std::make_unique<Program>();
  p->kind = Program::Kind::kPi;
  p->pos = next().pos;
  size_t mark = scopeMark();
  p->binders = parseBinders();
  expect(Tok::kColon, "':' after the variables of pi");
  p->kids.push_back(parseProgram());
  popScope(mark);
  depth_ -= static_cast<int>(p->binders.size());
  return p;
}

std::unique_ptr<Program> Parser::parseCall() {
  const Token& name = next();
  if (peek().kind != Tok::kLParen)
    error(peek().pos, "expected '(' after '" + name.text + "' but found " + describe(peek()));
  auto p = std::make_unique<Program>();
  p->pos = name.pos;
  p->name = name.text;
  if (auto a = findAction(name.text)) {
    p->kind = Program::Kind::kAction;
    p->action = *a;
    p->args = parseArgs();
    checkArity(name, actionArity(*a), p->args.size());
    return p;
  }
  for (size_t i = 0; i < proc_sigs_.size(); ++i) {
    if (proc_sigs_[i].name != name.text) continue;
    p->kind = Program::Kind::kCall;
    p->proc = static_cast<int>(i);
    p->args = parseArgs();
    checkArity(name, proc_sigs_[i].arity, p->args.size());
    return p;
  }
  if (findFluent(name.text) || std::any_of(pred_sigs_.begin(), pred_sigs_.end(),
                                           [&](auto& s) { return s.name == name.text; }))
    error(name.pos, "'" + name.text + "' is a fluent or predicate, not an action or procedure " +
                        "(a test is written ?(" + name.text + "(...)))");
  std::vector<std::string> known = {"goTo", "grasp", "moveTo"};
  for (auto& s : proc_sigs_) known.push_back(s.name);
  std::string hint = closest(name.text, known);
  error(name.pos, "unknown action or procedure '" + name.text + "'" +
                      (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
}

// ---- public ----

Library parseLibrary(std::string_view text, const Domain& d, const std::string& file) {
  Library lib(d, file);
  Parser(text, d, file, Pos{}, &lib, false).parseFile();
  checkRecursion(lib);
  return lib;
}

Library loadLibrary(const std::filesystem::path& path, const Domain& d) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read the task file", path.string());
  std::stringstream text;
  text << in.rdbuf();
  return parseLibrary(text.str(), d, path.string());
}

std::string closest(std::string_view name, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_dist = 3;
  for (const auto& c : candidates) {
    // Levenshtein distance, one row at a time.
    std::vector<size_t> row(c.size() + 1);
    for (size_t j = 0; j <= c.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= name.size(); ++i) {
      size_t diag = row[0];
      row[0] = i;
      for (size_t j = 1; j <= c.size(); ++j) {
        size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (name[i - 1] != c[j - 1])});
        diag = up;
      }
    }
    if (row[c.size()] < best_dist && row[c.size()] < name.size()) {
      best_dist = row[c.size()];
      best = c;
    }
  }
  return best;
}

}  // namespace pegaso::golog
