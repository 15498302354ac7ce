// The recursive-descent parser of the task language, shared by
// parser.cpp (definitions, programs) and parse_formula.cpp
// (formulas, terms, sorts). Not a public header.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "controller/golog/ast.h"
#include "controller/golog/lexer.h"

namespace pegaso::golog {

class Parser {
 public:
  // `lib` receives the definitions (parseFile); it is null for a lone formula.
  // A goal formula may not name goal() or goalOn (they are defined by it).
  Parser(std::string_view text, const Domain& d, std::string file, Pos origin, Library* lib,
         bool goal_formula);

  void parseFile();
  // The whole text as one closed formula; *frame_size receives its slots.
  std::unique_ptr<Formula> parseSentence(int* frame_size);

 private:
  struct Signature {
    std::string name;
    int arity = 0;
    Pos pos;
  };

  // Tokens.
  const Token& peek(size_t ahead = 0) const;
  const Token& next();
  bool accept(Tok kind);
  bool acceptKeyword(const char* word);
  const Token& expect(Tok kind, const char* what);
  void expectKeyword(const char* word);
  const Token& expectName(const char* what);
  static bool isKeyword(const Token& t);
  [[noreturn]] void error(Pos pos, const std::string& message) const;
  [[noreturn]] void expected(const char* what) const;

  // Opens one level of nesting (parser.h's kMaxNesting) at `pos`.
  void enter(Pos pos);
  // One level of nesting while a parse function runs.
  class Nest {
   public:
    explicit Nest(Parser* p);
    ~Nest() { --p_->depth_; }
    Nest(const Nest&) = delete;
    Nest& operator=(const Nest&) = delete;

   private:
    Parser* p_;
  };

  // Definitions.
  void prescan();
  Proc& parseProc();
  void parsePred();
  std::vector<std::string> parseParams();
  int parseHeader(bool proc, std::vector<std::string>* params);

  // Programs.
  std::unique_ptr<Program> parseProgram();
  std::unique_ptr<Program> parseStep();
  std::unique_ptr<Program> parseParenthesised();
  std::unique_ptr<Program> parsePi();
  std::unique_ptr<Program> parseCall();

  // Formulas.
  std::unique_ptr<Formula> parseFormula();
  std::unique_ptr<Formula> parseOr();
  std::unique_ptr<Formula> parseAnd();
  std::unique_ptr<Formula> parseChain(Formula::Kind kind, Tok op,
                                      std::unique_ptr<Formula> (Parser::*operand)());
  std::unique_ptr<Formula> parseUnary();
  std::unique_ptr<Formula> parsePrimary();
  std::unique_ptr<Formula> parseAtom();
  std::vector<Term> parseArgs();
  Term parseTerm();
  // "x in Sort {, y in Sort}": binds them, each a level of nesting that the
  // caller closes after the body (depth_ -= size).
  std::vector<Binder> parseBinders();
  void checkArity(const Token& name, int arity, size_t given) const;

  // Scopes: the variables visible here, innermost last.
  int bind(const Token& name);
  size_t scopeMark() const { return scope_.size(); }
  void popScope(size_t mark) { scope_.resize(mark); }

  std::vector<Token> toks_;
  size_t at_ = 0;
  const Domain& domain_;
  std::string file_;
  Library* lib_;
  bool goal_formula_;
  std::vector<Signature> proc_sigs_, pred_sigs_;
  std::vector<std::pair<std::string, int>> scope_;
  int next_slot_ = 0;
  int depth_ = 0;  // the levels of nesting open now
};

// The candidate closest to `name` (edit distance at most 2), for "did you
// mean"; empty when none is close.
std::string closest(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace pegaso::golog
