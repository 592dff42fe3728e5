#include "stage2_parser/parser.hpp"

#include <algorithm>
#include <cctype>
#include <functional>

#include "stage1_lexer/lexer.hpp"

namespace stc {

namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

constexpr int kMaxDepth = 256;
// Expression trees taller than this are refused: later stages walk them recursively, and no real
// program needs 400 operators in one expression.
constexpr uint32_t kMaxExprDepth = 400;

class Parser {
 public:
  Parser(Ast& ast, std::vector<Token> toks, uint32_t file, Diagnostics& d, const ParseOptions& o)
      : ast_(ast), toks_(std::move(toks)), file_(file), diags_(d), opts_(o) {}

  CompilationUnit* run() {
    auto* cu = ast_.make<CompilationUnit>();
    cu->file = file_;
    while (!at_end()) {
      std::size_t before = pos_;
      top_level(*cu);
      if (pos_ == before) advance();  // guarantee progress
    }
    return cu;
  }

 private:
  Ast& ast_;
  std::vector<Token> toks_;
  uint32_t file_;
  Diagnostics& diags_;
  ParseOptions opts_;
  std::size_t pos_ = 0;
  bool panic_ = false;  // after a syntax error, stay quiet until the parser has resynchronised
  int depth_ = 0;

  // ------------------------------------------------------------ token helpers
  const Token& cur() const { return toks_[pos_]; }
  const Token& peek(std::size_t k = 1) const {
    return toks_[pos_ + k < toks_.size() ? pos_ + k : toks_.size() - 1];
  }
  bool at_end() const { return cur().kind == Tok::End; }
  void advance() {
    if (!at_end()) ++pos_;
  }
  bool is(Tok k) const { return cur().kind == k; }
  bool is_kw(const char* k) const { return cur().is_kw(k); }
  bool is_word(const char* w) const {  // a contextual word (SETUP, TEST, …) spelled as an identifier
    return cur().kind == Tok::Identifier && upper(cur().text) == w;
  }
  bool accept(Tok k) {
    if (is(k)) {
      advance();
      return true;
    }
    return false;
  }
  bool accept_kw(const char* k) {
    if (is_kw(k)) {
      advance();
      return true;
    }
    return false;
  }

  Loc end_loc() const {
    // The position just past the last character of the file.
    if (pos_ == 0) return cur().loc;
    const Token& last = toks_[toks_.size() >= 2 ? toks_.size() - 2 : 0];
    return Loc{last.loc.file, last.loc.line, last.loc.col + last.length};
  }

  void error_here(const std::string& msg) {
    if (!panic_) {
      // After an unterminated comment or pragma the end of file is that error's cascade: the root
      // cause is the only one reported.
      if (!at_end())
        diags_.error(cur().loc, msg);
      else if (cur().text != "unterminated")
        diags_.error(end_loc(), "unexpected end of file");
    }
    panic_ = true;
  }
  void expected(const std::string& what) { error_here("expected " + what + ", found " + describe(cur())); }

  bool expect(Tok k) {
    if (accept(k)) return true;
    expected(tok_name(k));
    return false;
  }
  bool expect_kw(const char* k) {
    if (accept_kw(k)) return true;
    expected(std::string("'") + k + "'");
    return false;
  }
  std::string expect_ident(Loc* loc = nullptr) {
    if (is(Tok::Identifier)) {
      if (loc) *loc = cur().loc;
      std::string s = cur().text;
      advance();
      panic_ = false;
      return s;
    }
    if (loc) *loc = cur().loc;
    std::string up = cur().text;
    for (char& c : up) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (!at_end() && is_keyword(up))  // e.g. STEP (SFC), R_EDGE (edge qualifier): peers reject them too
      error_here("expected identifier, found " + describe(cur()) + ": a keyword of IEC 61131-3 cannot be a name");
    else
      expected("identifier");
    return {};
  }

  // Skip to just after the next ';' or to a token that closes a construct.
  void sync_statement() {
    while (!at_end()) {
      if (accept(Tok::Semicolon)) break;
      if (is_block_end()) break;
      advance();
    }
  }
  bool is_block_end() const {
    if (cur().kind == Tok::Identifier) {
      std::string u = upper(cur().text);
      return u == "END_TEST" || u == "END_SETUP" || u == "END_TEARDOWN";
    }
    if (cur().kind != Tok::Keyword) return false;
    const std::string& t = cur().text;
    return t.rfind("END_", 0) == 0 || t == "ELSE" || t == "ELSIF" || t == "UNTIL" || t == "VAR" ||
           t == "FUNCTION" || t == "FUNCTION_BLOCK" || t == "PROGRAM" || t == "TYPE" || t == "CONFIGURATION";
  }
  bool is_pou_start() const { return is_kw("FUNCTION") || is_kw("FUNCTION_BLOCK") || is_kw("PROGRAM") ||
           is_kw("TYPE") || is_kw("CONFIGURATION") || is_kw("VAR_GLOBAL") || is_test_start(); }
  // TEST 'name', SETUP and TEARDOWN open test blocks only where they cannot be a variable's use.
  bool is_test_start() const {
    if (!opts_.allow_tests) return false;
    if (is_word("TEST")) return peek().kind == Tok::String;
    if (is_word("SETUP") || is_word("TEARDOWN")) {
      Tok n = peek().kind;
      return n != Tok::Assign && n != Tok::Dot && n != Tok::LParen && n != Tok::LBracket && n != Tok::Semicolon &&
             n != Tok::Colon && n != Tok::Comma && n != Tok::OutAssign;
    }
    return false;
  }
  void sync_top_level() {
    while (!at_end() && !is_pou_start()) advance();
    panic_ = false;
  }

  struct DepthGuard {
    Parser& p;
    bool ok;
    explicit DepthGuard(Parser& pp) : p(pp), ok(++pp.depth_ <= kMaxDepth) {
      if (!ok && !p.panic_) {
        p.diags_.error(p.cur().loc, "nesting too deep");
        p.panic_ = true;
      }
    }
    ~DepthGuard() { --p.depth_; }
  };

  // ------------------------------------------------------------ top level
  void top_level(CompilationUnit& cu) {
    if (is_kw("TYPE")) {
      type_block(cu);
    } else if (is_kw("FUNCTION") || is_kw("FUNCTION_BLOCK") || is_kw("PROGRAM")) {
      Pou* p = pou();
      if (p) {
        cu.pous.push_back(p);
        cu.items.push_back({CompilationUnit::ItemKind::Pou, p});
      }
    } else if (is_kw("VAR_GLOBAL")) {
      VarBlock* b = var_block();
      if (b) {
        cu.globals.push_back(b);
        cu.items.push_back({CompilationUnit::ItemKind::Globals, b});
      }
    } else if (is_kw("CONFIGURATION")) {
      Configuration* c = configuration();
      if (c) {
        cu.configs.push_back(c);
        cu.items.push_back({CompilationUnit::ItemKind::Config, c});
      }
    } else if (is_test_start()) {
      TestBlock* t = test_block();
      if (t) {
        cu.tests.push_back(t);
        cu.items.push_back({CompilationUnit::ItemKind::Test, t});
      }
    } else {
      if (opts_.allow_tests)
        expected("a declaration (TYPE, FUNCTION, FUNCTION_BLOCK, PROGRAM, CONFIGURATION, VAR_GLOBAL or TEST)");
      else
        expected("a declaration (TYPE, FUNCTION, FUNCTION_BLOCK, PROGRAM, CONFIGURATION or VAR_GLOBAL)");
      advance();
      sync_top_level();
    }
  }

  void type_block(CompilationUnit& cu) {
    Loc block_loc = cur().loc;
    advance();  // TYPE
    std::size_t first = cu.types.size();
    while (!at_end() && !is_kw("END_TYPE")) {
      if (is_pou_start()) {
        expected("'END_TYPE'");
        return;
      }
      std::size_t before = pos_;
      auto* td = ast_.make<TypeDecl>();
      td->name = expect_ident(&td->loc);
      if (td->name.empty()) {
        sync_statement();
        if (pos_ == before) advance();
        continue;
      }
      if (!expect(Tok::Colon)) {
        sync_statement();
        continue;
      }
      td->spec = type_spec(true);
      if (accept(Tok::Assign)) td->init = initializer();
      if (!td->spec) {
        sync_statement();
        continue;
      }
      if (!accept(Tok::Semicolon)) {
        // `END_STRUCT` may stand without ';' before END_TYPE or the next declaration.
        if (!(td->spec->kind == TypeSpecKind::Struct && (is_kw("END_TYPE") || is(Tok::Identifier)))) {
          expected("';'");
          sync_statement();
        }
      }
      td->opens_block = td->closes_block = false;
      cu.types.push_back(td);
      cu.items.push_back({CompilationUnit::ItemKind::Type, td});
    }
    if (cu.types.size() > first) {
      cu.types[first]->opens_block = true;
      cu.types[first]->block_loc = block_loc;
      cu.types.back()->closes_block = true;
      cu.types.back()->block_end_loc = cur().loc;
    }
    expect_kw("END_TYPE");
    panic_ = false;
  }

  // type_spec: named type, STRING[n], ARRAY[..] OF spec, and in TYPE blocks also STRUCT, enums, subranges.
  TypeSpec* type_spec(bool in_type_decl) {
    DepthGuard g(*this);
    if (!g.ok) return nullptr;
    auto* ts = ast_.make<TypeSpec>();
    ts->loc = cur().loc;
    if (is_kw("STRUCT")) {
      advance();
      ts->kind = TypeSpecKind::Struct;
      while (!at_end() && !is_kw("END_STRUCT")) {
        std::size_t before = pos_;
        if (!var_decl_line(ts->members, VarSection::Var, false)) sync_statement();
        if (pos_ == before) advance();
        if (is_pou_start() || is_kw("END_TYPE")) break;
      }
      ts->end_loc = cur().loc;
      expect_kw("END_STRUCT");
      return ts;
    }
    if (is(Tok::LParen)) {  // enumeration
      ts->kind = TypeSpecKind::Enum;
      enum_values(*ts);
      return ts;
    }
    if (is_kw("ARRAY")) {
      advance();
      ts->kind = TypeSpecKind::Array;
      if (!expect(Tok::LBracket)) return nullptr;
      do {
        ArrayDim d;
        d.lo = expression();
        if (!expect(Tok::DotDot)) return nullptr;
        d.hi = expression();
        if (!d.lo || !d.hi) return nullptr;
        ts->dims.push_back(d);
      } while (accept(Tok::Comma));
      if (!expect(Tok::RBracket)) return nullptr;
      if (!expect_kw("OF")) return nullptr;
      ts->elem = type_spec(false);
      return ts->elem ? ts : nullptr;
    }
    if (is_kw("STRING") || is_kw("WSTRING")) {
      ts->kind = TypeSpecKind::String;
      ts->wide = is_kw("WSTRING");
      ts->name = cur().text;
      advance();
      if (accept(Tok::LBracket)) {
        ts->length = expression();
        if (!expect(Tok::RBracket)) return nullptr;
      } else if (is(Tok::LParen) && peek().kind == Tok::Integer && peek(2).kind == Tok::RParen) {
        advance();  // STRING(80), an accepted variant
        ts->length = expression();
        expect(Tok::RParen);
      }
      return ts;
    }
    if (is(Tok::Identifier) || cur().kind == Tok::Keyword) {
      if (cur().kind == Tok::Keyword && !is_type_keyword(cur().text)) {
        expected("a type");
        return nullptr;
      }
      ts->kind = TypeSpecKind::Named;
      ts->name = cur().kind == Tok::Keyword ? cur().text : cur().text;
      advance();
      panic_ = false;
      if (is(Tok::LParen)) {
        // `INT (0..100)` subrange or `INT (A := 1, B := 2)` typed enumeration
        std::size_t save = pos_;
        advance();
        bool is_enum = is(Tok::Identifier) && (peek().kind == Tok::Comma || peek().kind == Tok::RParen ||
                                                  peek().kind == Tok::Assign);
        pos_ = save;
        if (is_enum) {
          ts->kind = TypeSpecKind::Enum;
          enum_values(*ts);
        } else {
          advance();
          ts->kind = TypeSpecKind::Subrange;
          ts->lo = expression();
          if (!expect(Tok::DotDot)) return nullptr;
          ts->hi = expression();
          if (!expect(Tok::RParen)) return nullptr;
          if (!ts->lo || !ts->hi) return nullptr;
        }
      }
      (void)in_type_decl;
      return ts;
    }
    expected("a type");
    return nullptr;
  }

  static bool is_type_keyword(const std::string& k) {
    static const char* names[] = {"BOOL",  "SINT",  "INT",   "DINT",  "LINT",  "USINT", "UINT",
                                  "UDINT", "ULINT", "BYTE",  "WORD",  "DWORD", "LWORD", "REAL",
                                  "LREAL", "TIME",  "LTIME", "DATE",  "TIME_OF_DAY", "TOD", "DATE_AND_TIME",
                                  "DT",    "CHAR",  "WCHAR", "LDATE", "LTOD", "LDT"};
    for (const char* n : names)
      if (k == n) return true;
    return false;
  }

  void enum_values(TypeSpec& ts) {
    expect(Tok::LParen);
    do {
      EnumValue v;
      v.name = expect_ident(&v.loc);
      if (v.name.empty()) break;
      if (accept(Tok::Assign)) v.value = expression();
      ts.values.push_back(v);
    } while (accept(Tok::Comma));
    ts.end_loc = cur().loc;
    expect(Tok::RParen);
  }

  Initializer* initializer() {
    DepthGuard g(*this);
    if (!g.ok) return nullptr;
    auto* in = ast_.make<Initializer>();
    in->loc = cur().loc;
    if (is(Tok::LBracket)) {
      advance();
      in->kind = InitKind::Array;
      if (!is(Tok::RBracket)) {
        do {
          ArrayInitItem item;
          if (is(Tok::Integer) && peek().kind == Tok::LParen) {
            auto* rep = ast_.make<Expr>();
            rep->kind = ExprKind::IntLit;
            rep->loc = cur().loc;
            rep->ival = cur().ivalue;
            rep->text = cur().spelling;
            advance();
            advance();  // (
            item.repeat = rep;
            if (!is(Tok::RParen)) item.value = initializer();
            expect(Tok::RParen);
          } else {
            item.value = initializer();
            if (!item.value) return nullptr;
          }
          in->items.push_back(item);
        } while (accept(Tok::Comma));
      }
      expect(Tok::RBracket);
      return in;
    }
    if (is(Tok::LParen) && peek().kind == Tok::Identifier && peek(2).kind == Tok::Assign) {
      advance();
      in->kind = InitKind::Struct;
      do {
        StructInitItem f;
        f.name = expect_ident(&f.loc);
        if (f.name.empty()) return nullptr;
        if (!expect(Tok::Assign)) return nullptr;
        f.value = initializer();
        if (!f.value) return nullptr;
        in->fields.push_back(f);
      } while (accept(Tok::Comma));
      expect(Tok::RParen);
      return in;
    }
    in->kind = InitKind::Expr;
    in->expr = expression();
    return in->expr ? in : nullptr;
  }

  static VarSection section_of(const std::string& k) {
    if (k == "VAR") return VarSection::Var;
    if (k == "VAR_TEMP") return VarSection::Temp;
    if (k == "VAR_INPUT") return VarSection::Input;
    if (k == "VAR_OUTPUT") return VarSection::Output;
    if (k == "VAR_IN_OUT") return VarSection::InOut;
    if (k == "VAR_GLOBAL") return VarSection::Global;
    if (k == "VAR_EXTERNAL") return VarSection::External;
    if (k == "VAR_ACCESS") return VarSection::Access;
    return VarSection::Config;
  }
  bool is_var_block_start() const {
    if (cur().kind != Tok::Keyword) return false;
    const std::string& t = cur().text;
    return t == "VAR" || t == "VAR_TEMP" || t == "VAR_INPUT" || t == "VAR_OUTPUT" || t == "VAR_IN_OUT" ||
           t == "VAR_GLOBAL" || t == "VAR_EXTERNAL" || t == "VAR_ACCESS" || t == "VAR_CONFIG";
  }

  VarBlock* var_block() {
    auto* b = ast_.make<VarBlock>();
    b->loc = cur().loc;
    b->section = section_of(cur().text);
    advance();
    for (;;) {
      if (accept_kw("CONSTANT")) b->constant = true;
      else if (accept_kw("RETAIN")) b->retain = true;
      else if (accept_kw("NON_RETAIN")) b->non_retain = true;
      else if (cur().kind == Tok::Identifier && upper(cur().text) == "PERSISTENT") {
        // CODESYS/TwinCAT's VAR PERSISTENT is no IEC 61131-3 qualifier: say so instead of a parse error.
        diags_.error(cur().loc, "PERSISTENT is a vendor extension (CODESYS), not IEC 61131-3: use RETAIN "
                                "(kept across a warm restart by deltaplc-runtime)");
        advance();
      } else break;
    }
    while (!at_end() && !is_kw("END_VAR")) {
      if (is_pou_start() && !is_kw("VAR_GLOBAL")) break;
      if (is_var_block_start() || is_kw("END_FUNCTION") || is_kw("END_FUNCTION_BLOCK") ||
          is_kw("END_PROGRAM")) {
        break;
      }
      std::size_t before = pos_;
      if (!var_decl_line(b->vars, b->section, true)) sync_statement();
      if (pos_ == before) advance();
    }
    b->end_loc = cur().loc;
    expect_kw("END_VAR");
    panic_ = false;
    for (VarDecl* v : b->vars) {
      v->constant = b->constant;
      v->retain = b->retain;
      v->non_retain = b->non_retain;
    }
    return b;
  }

  // `a, b AT %IX0.0 : TYPE := init;`
  bool var_decl_line(std::vector<VarDecl*>& out, VarSection sec, bool allow_at) {
    std::vector<std::pair<std::string, Loc>> names;
    do {
      Loc l;
      std::string n = expect_ident(&l);
      if (n.empty()) return false;
      names.push_back({n, l});
    } while (accept(Tok::Comma));
    std::string located;
    if (accept_kw("AT")) {
      if (!allow_at || !is(Tok::DirectAddr)) {
        expected("a direct address such as %IX0.0");
        return false;
      }
      located = cur().text;
      advance();
    }
    if (!expect(Tok::Colon)) return false;
    TypeSpec* ts = type_spec(false);
    if (!ts) return false;
    Initializer* init = nullptr;
    if (accept(Tok::Assign)) {
      init = initializer();
      if (!init) return false;
    }
    if (!expect(Tok::Semicolon)) return false;
    for (auto& [n, l] : names) {
      auto* v = ast_.make<VarDecl>();
      v->name = n;
      v->loc = l;
      v->type = ts;
      v->init = init;
      v->located = located;
      v->section = sec;
      out.push_back(v);
    }
    return true;
  }

  Pou* pou() {
    auto* p = ast_.make<Pou>();
    p->loc = p->kw_loc = cur().loc;
    const char* end_kw;
    if (is_kw("FUNCTION")) {
      p->kind = PouKind::Function;
      end_kw = "END_FUNCTION";
    } else if (is_kw("FUNCTION_BLOCK")) {
      p->kind = PouKind::FunctionBlock;
      end_kw = "END_FUNCTION_BLOCK";
    } else {
      p->kind = PouKind::Program;
      end_kw = "END_PROGRAM";
    }
    advance();
    p->name = expect_ident(&p->loc);
    if (p->name.empty()) {
      sync_top_level();
      return nullptr;
    }
    if (p->kind == PouKind::Function) {
      if (expect(Tok::Colon)) p->result = type_spec(false);
    }
    while (is_var_block_start()) p->blocks.push_back(var_block());
    p->body = statements([&] { return is_kw(end_kw); });
    p->end_loc = cur().loc;
    if (!accept_kw(end_kw)) {
      expected(std::string("'") + end_kw + "'");
      sync_top_level();
    }
    panic_ = false;
    return p;
  }

  Configuration* configuration() {
    auto* c = ast_.make<Configuration>();
    c->kw_loc = cur().loc;
    advance();
    c->name = expect_ident(&c->loc);
    while (is_kw("VAR_GLOBAL")) c->globals.push_back(var_block());
    if (is_kw("RESOURCE")) {
      while (is_kw("RESOURCE")) {
        auto* r = ast_.make<Resource>();
        r->kw_loc = cur().loc;
        advance();
        r->name = expect_ident(&r->loc);
        if (accept_kw("ON")) r->on = expect_ident();
        resource_body(*r, "END_RESOURCE");
        r->end_loc = cur().loc;
        expect_kw("END_RESOURCE");
        accept(Tok::Semicolon);
        c->resources.push_back(r);
      }
    } else {
      auto* r = ast_.make<Resource>();
      r->loc = c->loc;
      resource_body(*r, "END_CONFIGURATION");
      c->resources.push_back(r);
    }
    if (is_kw("VAR_ACCESS") || is_kw("VAR_CONFIG")) {
      error_here("VAR_ACCESS and VAR_CONFIG are not supported");
      while (!at_end() && !is_kw("END_CONFIGURATION")) advance();
    }
    c->end_loc = cur().loc;
    expect_kw("END_CONFIGURATION");
    panic_ = false;
    return c;
  }

  void resource_body(Resource& r, const char* end_kw) {
    while (!at_end() && !is_kw(end_kw)) {
      std::size_t before = pos_;
      if (is_kw("VAR_GLOBAL")) {
        r.globals.push_back(var_block());
      } else if (is_kw("TASK")) {
        task_decl(r);
      } else if (is_kw("PROGRAM")) {
        program_config(r);
      } else if (is_kw("END_CONFIGURATION") || is_kw("RESOURCE") || is_kw("VAR_ACCESS") ||
                 is_kw("VAR_CONFIG")) {
        return;
      } else {
        expected("TASK, PROGRAM or VAR_GLOBAL");
        sync_statement();
      }
      if (pos_ == before) advance();
    }
  }

  void task_decl(Resource& r) {
    auto* t = ast_.make<TaskDecl>();
    t->kw_loc = cur().loc;
    advance();
    t->name = expect_ident(&t->loc);
    if (!expect(Tok::LParen)) {
      sync_statement();
      return;
    }
    if (!is(Tok::RParen)) {
      do {
        if (!(is_kw("INTERVAL") || is_kw("PRIORITY") || is_kw("SINGLE"))) {
          expected("INTERVAL, PRIORITY or SINGLE");
          sync_statement();
          return;
        }
        std::string k = cur().text;
        advance();
        if (!expect(Tok::Assign)) {
          sync_statement();
          return;
        }
        Expr* e = expression();
        if (k == "INTERVAL") t->interval = e;
        else if (k == "PRIORITY") t->priority = e;
        else t->single = e;
      } while (accept(Tok::Comma));
    }
    expect(Tok::RParen);
    if (expect(Tok::Semicolon)) panic_ = false;
    r.tasks.push_back(t);
  }

  void program_config(Resource& r) {
    auto* p = ast_.make<ProgramConfig>();
    p->kw_loc = cur().loc;
    advance();
    if (accept_kw("RETAIN")) p->retain = true;
    else accept_kw("NON_RETAIN");
    p->name = expect_ident(&p->loc);
    if (accept_kw("WITH")) p->task = expect_ident(&p->task_loc);
    if (!expect(Tok::Colon)) {
      sync_statement();
      return;
    }
    p->type = expect_ident(&p->type_loc);
    if (accept(Tok::LParen)) {
      if (!is(Tok::RParen)) p->args = call_args();
      expect(Tok::RParen);
    }
    if (expect(Tok::Semicolon)) panic_ = false;
    r.programs.push_back(p);
  }

  TestBlock* test_block() {
    auto* t = ast_.make<TestBlock>();
    t->loc = cur().loc;
    std::string w = upper(cur().text);
    advance();
    const char* end_word;
    if (w == "TEST") {
      t->kind = TestBlockKind::Test;
      end_word = "END_TEST";
      if (is(Tok::String)) {
        t->name = cur().text;
        advance();
      } else {
        expected("the test's name as a string");
      }
    } else if (w == "SETUP") {
      t->kind = TestBlockKind::Setup;
      end_word = "END_SETUP";
    } else {
      t->kind = TestBlockKind::Teardown;
      end_word = "END_TEARDOWN";
    }
    while (is_var_block_start()) t->blocks.push_back(var_block());
    t->body = statements([&] { return is_word(end_word); });
    t->end_loc = cur().loc;
    if (is_word(end_word)) {
      advance();
    } else {
      expected(std::string("'") + end_word + "'");
      sync_top_level();
    }
    panic_ = false;
    return t;
  }

  // ------------------------------------------------------------ statements
  std::vector<Stmt*> statements(const std::function<bool()>& stop) {
    std::vector<Stmt*> out;
    DepthGuard g(*this);
    if (!g.ok) {
      while (!at_end()) advance();
      return out;
    }
    while (!at_end() && !stop()) {
      // A closing keyword that is not ours (END_IF without IF, …): the caller reports the missing end.
      if (is_block_end() || is_pou_start()) return out;
      std::size_t before = pos_;
      Stmt* s = statement();
      if (s) out.push_back(s);
      if (pos_ == before) advance();
    }
    return out;
  }

  Stmt* make_stmt(StmtKind k, Loc l) {
    auto* s = ast_.make<Stmt>();
    s->kind = k;
    s->loc = l;
    return s;
  }

  // The ';' that ends every statement.
  void end_statement() {
    if (accept(Tok::Semicolon)) {
      panic_ = false;
      return;
    }
    expected("';'");
    sync_statement();
  }

  Stmt* statement() {
    Loc l = cur().loc;
    if (accept(Tok::Semicolon)) return make_stmt(StmtKind::Empty, l);
    if (is_kw("IF")) return if_stmt();
    if (is_kw("CASE")) return case_stmt();
    if (is_kw("FOR")) return for_stmt();
    if (is_kw("WHILE")) return while_stmt();
    if (is_kw("REPEAT")) return repeat_stmt();
    if (accept_kw("EXIT")) {
      Stmt* s = make_stmt(StmtKind::Exit, l);
      end_statement();
      return s;
    }
    if (accept_kw("CONTINUE")) {
      Stmt* s = make_stmt(StmtKind::Continue, l);
      end_statement();
      return s;
    }
    if (accept_kw("RETURN")) {
      Stmt* s = make_stmt(StmtKind::Return, l);
      end_statement();
      return s;
    }
    if (!(is(Tok::Identifier))) {
      expected("a statement");
      sync_statement();
      return nullptr;
    }
    Expr* target = postfix();
    if (!target) {
      sync_statement();
      return nullptr;
    }
    if (accept(Tok::Assign)) {
      Stmt* s = make_stmt(StmtKind::Assign, l);
      s->lhs = target;
      s->rhs = expression();
      if (!s->rhs) {
        sync_statement();
        return nullptr;
      }
      end_statement();
      return s;
    }
    if (target->kind == ExprKind::Call) {
      Stmt* s = make_stmt(StmtKind::Call, l);
      s->call = target;
      end_statement();
      return s;
    }
    expected("':='");
    sync_statement();
    return nullptr;
  }

  Stmt* if_stmt() {
    Stmt* s = make_stmt(StmtKind::If, cur().loc);
    advance();
    IfBranch b;
    b.loc = s->loc;
    b.cond = expression();
    expect_kw("THEN");
    b.body = statements([&] { return is_kw("ELSIF") || is_kw("ELSE") || is_kw("END_IF"); });
    s->branches.push_back(b);
    while (is_kw("ELSIF")) {
      IfBranch e;
      e.loc = cur().loc;
      advance();
      e.cond = expression();
      expect_kw("THEN");
      e.body = statements([&] { return is_kw("ELSIF") || is_kw("ELSE") || is_kw("END_IF"); });
      s->branches.push_back(e);
    }
    s->else_loc = cur().loc;
    if (accept_kw("ELSE")) {
      s->has_else = true;
      s->else_body = statements([&] { return is_kw("END_IF"); });
    }
    s->end_loc = cur().loc;
    if (expect_kw("END_IF")) end_statement();
    for (auto& br : s->branches)
      if (!br.cond) return nullptr;
    return s;
  }

  // Looks ahead for `label {, label} :` (not `:=`) at the start of a CASE branch.
  bool at_case_labels() {
    std::size_t save = pos_;
    bool saved_panic = panic_;
    panic_ = true;  // speculative: no diagnostics
    int errors_before = diags_.error_count();
    bool ok = false;
    for (;;) {
      Expr* e = case_label_expr();
      if (!e) break;
      if (accept(Tok::DotDot)) {
        if (!case_label_expr()) break;
      }
      if (accept(Tok::Comma)) continue;
      ok = is(Tok::Colon);
      break;
    }
    (void)errors_before;
    pos_ = save;
    panic_ = saved_panic;
    return ok;
  }
  Expr* case_label_expr() {
    // A constant: [-] literal, typed literal, or a (qualified) name.
    if (is(Tok::Integer) || is(Tok::Minus) || is(Tok::TypedPrefix) || is(Tok::Identifier) ||
        is(Tok::String) || is_kw("TRUE") || is_kw("FALSE") || is(Tok::Plus)) {
      return additive();
    }
    return nullptr;
  }

  Stmt* case_stmt() {
    Stmt* s = make_stmt(StmtKind::Case, cur().loc);
    advance();
    s->selector = expression();
    expect_kw("OF");
    while (!at_end() && !is_kw("END_CASE") && !is_kw("ELSE")) {
      std::size_t before = pos_;
      CaseBranch br;
      br.loc = cur().loc;
      do {
        CaseLabel lab;
        lab.lo = case_label_expr();
        if (!lab.lo) {
          expected("a case label");
          sync_statement();
          break;
        }
        if (accept(Tok::DotDot)) lab.hi = case_label_expr();
        br.labels.push_back(lab);
      } while (accept(Tok::Comma));
      if (!expect(Tok::Colon)) {
        sync_statement();
        if (pos_ == before) advance();
        continue;
      }
      panic_ = false;
      br.body = statements([&] { return is_kw("END_CASE") || is_kw("ELSE") || at_case_labels(); });
      s->cases.push_back(br);
      if (pos_ == before) advance();
    }
    s->else_loc = cur().loc;
    if (accept_kw("ELSE")) {
      s->has_else = true;
      s->else_body = statements([&] { return is_kw("END_CASE"); });
    }
    s->end_loc = cur().loc;
    if (expect_kw("END_CASE")) end_statement();
    return s->selector ? s : nullptr;
  }

  Stmt* for_stmt() {
    Stmt* s = make_stmt(StmtKind::For, cur().loc);
    advance();
    if (!is(Tok::Identifier)) {
      expected("identifier");
      sync_statement();
      return nullptr;
    }
    s->var = name_expr();
    expect(Tok::Assign);
    s->from = expression();
    expect_kw("TO");
    s->to = expression();
    if (accept_kw("BY")) s->by = expression();
    expect_kw("DO");
    s->body = statements([&] { return is_kw("END_FOR"); });
    s->end_loc = cur().loc;
    if (expect_kw("END_FOR")) end_statement();
    return (s->from && s->to) ? s : nullptr;
  }

  Stmt* while_stmt() {
    Stmt* s = make_stmt(StmtKind::While, cur().loc);
    advance();
    s->cond = expression();
    expect_kw("DO");
    s->body = statements([&] { return is_kw("END_WHILE"); });
    s->end_loc = cur().loc;
    if (expect_kw("END_WHILE")) end_statement();
    return s->cond ? s : nullptr;
  }

  Stmt* repeat_stmt() {
    Stmt* s = make_stmt(StmtKind::Repeat, cur().loc);
    advance();
    s->body = statements([&] { return is_kw("UNTIL"); });
    s->else_loc = cur().loc;
    expect_kw("UNTIL");
    s->cond = expression();
    s->end_loc = cur().loc;
    if (expect_kw("END_REPEAT")) end_statement();
    return s->cond ? s : nullptr;
  }

  // ------------------------------------------------------------ expressions
  Expr* make_expr(ExprKind k, Loc l) {
    auto* e = ast_.make<Expr>();
    e->kind = k;
    e->loc = l;
    return e;
  }
  // Sets the height of `e` from its children; refuses trees taller than kMaxExprDepth.
  Expr* sized(Expr* e, uint32_t child_depth) {
    e->depth = child_depth + 1;
    if (e->depth > kMaxExprDepth) {
      if (!panic_) diags_.error(e->loc, "expression too complex (more than " + std::to_string(kMaxExprDepth) +
                                           " nested operations)");
      panic_ = true;
      return nullptr;
    }
    return e;
  }

  Expr* binary(BinOp op, Expr* l, Expr* r, Loc op_loc) {
    if (!l || !r) return nullptr;
    Expr* e = make_expr(ExprKind::Binary, l->loc);
    e->binop = op;
    e->lhs = l;
    e->rhs = r;
    e->op_loc = op_loc;
    return sized(e, std::max(l->depth, r->depth));
  }

  Expr* expression() {
    DepthGuard g(*this);
    if (!g.ok) return nullptr;
    Expr* l = xor_expr();
    while (is_kw("OR")) {
      Loc o = cur().loc;
      advance();
      l = binary(BinOp::Or, l, xor_expr(), o);
    }
    return l;
  }
  Expr* xor_expr() {
    Expr* l = and_expr();
    while (is_kw("XOR")) {
      Loc o = cur().loc;
      advance();
      l = binary(BinOp::Xor, l, and_expr(), o);
    }
    return l;
  }
  Expr* and_expr() {
    Expr* l = equality();
    while (is_kw("AND") || is(Tok::Amp)) {
      Loc o = cur().loc;
      advance();
      l = binary(BinOp::And, l, equality(), o);
    }
    return l;
  }
  Expr* equality() {
    Expr* l = comparison();
    while (is(Tok::Eq) || is(Tok::Neq)) {
      BinOp op = is(Tok::Eq) ? BinOp::Eq : BinOp::Neq;
      Loc o = cur().loc;
      advance();
      l = binary(op, l, comparison(), o);
    }
    return l;
  }
  Expr* comparison() {
    Expr* l = additive();
    while (is(Tok::Lt) || is(Tok::Le) || is(Tok::Gt) || is(Tok::Ge)) {
      BinOp op = is(Tok::Lt) ? BinOp::Lt : is(Tok::Le) ? BinOp::Le : is(Tok::Gt) ? BinOp::Gt : BinOp::Ge;
      Loc o = cur().loc;
      advance();
      l = binary(op, l, additive(), o);
    }
    return l;
  }
  Expr* additive() {
    Expr* l = multiplicative();
    while (is(Tok::Plus) || is(Tok::Minus)) {
      BinOp op = is(Tok::Plus) ? BinOp::Add : BinOp::Sub;
      Loc o = cur().loc;
      advance();
      l = binary(op, l, multiplicative(), o);
    }
    return l;
  }
  Expr* multiplicative() {
    Expr* l = power();
    while (is(Tok::Star) || is(Tok::Slash) || is_kw("MOD")) {
      BinOp op = is(Tok::Star) ? BinOp::Mul : is(Tok::Slash) ? BinOp::Div : BinOp::Mod;
      Loc o = cur().loc;
      advance();
      l = binary(op, l, power(), o);
    }
    return l;
  }
  // IEC 61131-3 3rd ed. table 71: unary minus and NOT bind tighter than `**`, which is left-associative.
  Expr* power() {
    Expr* l = unary();
    while (is(Tok::Power)) {
      Loc o = cur().loc;
      advance();
      l = binary(BinOp::Pow, l, unary(), o);
    }
    return l;
  }
  Expr* unary() {
    DepthGuard g(*this);
    if (!g.ok) return nullptr;
    Loc l = cur().loc;
    if (is(Tok::Minus) || is(Tok::Plus) || is_kw("NOT")) {
      UnOp op = is(Tok::Minus) ? UnOp::Neg : is(Tok::Plus) ? UnOp::Plus : UnOp::Not;
      advance();
      Expr* operand = unary();
      if (!operand) return nullptr;
      Expr* e = make_expr(ExprKind::Unary, l);
      e->unop = op;
      e->lhs = operand;
      return sized(e, operand->depth);
    }
    return primary();
  }

  Expr* primary() {
    Loc l = cur().loc;
    switch (cur().kind) {
      case Tok::Integer: {
        Expr* e = make_expr(ExprKind::IntLit, l);
        e->ival = cur().ivalue;
        e->text = cur().spelling;
        advance();
        panic_ = false;
        return e;
      }
      case Tok::Real: {
        Expr* e = make_expr(ExprKind::RealLit, l);
        e->rval = cur().rvalue;
        e->text = cur().spelling;
        advance();
        panic_ = false;
        return e;
      }
      case Tok::String:
      case Tok::WString: {
        Expr* e = make_expr(ExprKind::StringLit, l);
        e->text = cur().text;
        e->wide = cur().kind == Tok::WString;
        advance();
        return e;
      }
      case Tok::Time: {
        Expr* e = make_expr(ExprKind::TimeLit, l);
        e->ival = cur().ivalue;
        e->text = cur().spelling;
        e->time_kind = cur().text.empty() ? 0 : cur().text == "DATE" ? 'D' : cur().text == "TOD" ? 'T' : 'X';
        advance();
        return e;
      }
      case Tok::TypedPrefix: return typed_literal();
      case Tok::LParen: {
        advance();
        Expr* inner = expression();
        if (!expect(Tok::RParen) || !inner) return nullptr;
        Expr* e = make_expr(ExprKind::Paren, l);
        e->lhs = inner;
        return sized(e, inner->depth);
      }
      case Tok::Keyword:
        // The operators' function forms: MOD(a, b), AND(a, b), OR(…), XOR(…) (ADD, SUB… are plain names).
        if ((is_kw("MOD") || is_kw("AND") || is_kw("OR") || is_kw("XOR")) && peek().kind == Tok::LParen) {
          Expr* name = make_expr(ExprKind::Name, l);
          name->text = cur().text;
          advance();
          advance();
          Expr* c = make_expr(ExprKind::Call, l);
          c->lhs = name;
          c->text = name->text;
          if (!is(Tok::RParen)) c->args = call_args();
          if (!expect(Tok::RParen)) return nullptr;
          return c;
        }
        if (is_kw("TRUE") || is_kw("FALSE")) {
          Expr* e = make_expr(ExprKind::BoolLit, l);
          e->bval = is_kw("TRUE");
          advance();
          return e;
        }
        break;
      case Tok::Identifier: return postfix();
      default: break;
    }
    error_here(at_end() ? "unexpected end of file" : "expected expression, found " + describe(cur()));
    return nullptr;
  }

  Expr* typed_literal() {
    Expr* e = make_expr(ExprKind::TypedLit, cur().loc);
    e->text = cur().text;
    advance();
    Loc l = cur().loc;
    bool neg = false;
    if (is(Tok::Minus) || is(Tok::Plus)) {
      neg = is(Tok::Minus);
      advance();
    }
    Expr* inner = nullptr;
    if (is(Tok::Integer) || is(Tok::Real)) {
      inner = primary();
    } else if (is_kw("TRUE") || is_kw("FALSE") || is(Tok::String)) {
      inner = primary();
    } else if (is(Tok::Identifier)) {
      inner = make_expr(ExprKind::Name, cur().loc);
      inner->text = cur().text;
      advance();
    } else {
      expected("a literal after '" + e->text + "#'");
      return nullptr;
    }
    if (!inner) return nullptr;
    if (neg) {
      Expr* u = make_expr(ExprKind::Unary, l);
      u->unop = UnOp::Neg;
      u->lhs = inner;
      inner = u;
    }
    e->lhs = inner;
    return e;
  }

  Expr* name_expr() {
    Expr* e = make_expr(ExprKind::Name, cur().loc);
    e->text = cur().text;
    advance();
    panic_ = false;
    return e;
  }

  // name { .member | [indices] | (args) }
  Expr* postfix() {
    Expr* e = name_expr();
    for (;;) {
      if (is(Tok::Dot)) {
        Loc dot = cur().loc;
        advance();
        if (!is(Tok::Identifier)) {
          expected("a member name");
          return nullptr;
        }
        Expr* m = make_expr(ExprKind::Member, e->loc);
        m->lhs = e;
        m->text = cur().text;
        m->op_loc = cur().loc;
        (void)dot;
        advance();
        e = sized(m, e->depth);
        if (!e) return nullptr;
      } else if (is(Tok::LBracket)) {
        advance();
        Expr* ix = make_expr(ExprKind::Index, e->loc);
        ix->lhs = e;
        do {
          Expr* i = expression();
          if (!i) return nullptr;
          ix->indices.push_back(i);
        } while (accept(Tok::Comma));
        if (!expect(Tok::RBracket)) return nullptr;
        uint32_t d = e->depth;
        for (Expr* i : ix->indices) d = std::max(d, i->depth);
        e = sized(ix, d);
        if (!e) return nullptr;
      } else if (is(Tok::LParen)) {
        DepthGuard g(*this);
        if (!g.ok) return nullptr;
        advance();
        Expr* c = make_expr(ExprKind::Call, e->loc);
        c->lhs = e;
        if (e->kind == ExprKind::Name) c->text = e->text;
        if (!is(Tok::RParen)) c->args = call_args();
        if (!expect(Tok::RParen)) return nullptr;
        uint32_t d = e->depth;
        for (const Arg& a : c->args) d = std::max(d, a.value->depth);
        e = sized(c, d);
        if (!e) return nullptr;
      } else {
        return e;
      }
    }
  }

  std::vector<Arg> call_args() {
    std::vector<Arg> args;
    do {
      Arg a;
      if (is_kw("NOT") && peek().kind == Tok::Identifier && peek(2).kind == Tok::OutAssign) {
        advance();
        a.negated = true;
      }
      if (is(Tok::Identifier) && (peek().kind == Tok::Assign || peek().kind == Tok::OutAssign)) {
        a.name = cur().text;
        a.name_loc = cur().loc;
        advance();
        a.is_output = is(Tok::OutAssign);
        advance();
      } else if ((is_kw("EN") || is_kw("ENO")) && (peek().kind == Tok::Assign || peek().kind == Tok::OutAssign)) {
        a.name = cur().text;
        a.name_loc = cur().loc;
        advance();
        a.is_output = is(Tok::OutAssign);
        advance();
      }
      a.value = expression();
      if (!a.value) return args;
      args.push_back(a);
    } while (accept(Tok::Comma));
    return args;
  }
};

}  // namespace

CompilationUnit* parse(Ast& ast, const SourceManager& sm, uint32_t file, Diagnostics& diags,
                       const ParseOptions& opts) {
  std::vector<Comment> comments;
  std::vector<Token> toks = lex(sm, file, diags, opts.keep_comments ? &comments : nullptr);
  CompilationUnit* cu = Parser(ast, std::move(toks), file, diags, opts).run();
  cu->comments = std::move(comments);
  ast.units.push_back(cu);
  return cu;
}

const char* section_keyword(VarSection s) {
  switch (s) {
    case VarSection::Var: return "VAR";
    case VarSection::Temp: return "VAR_TEMP";
    case VarSection::Input: return "VAR_INPUT";
    case VarSection::Output: return "VAR_OUTPUT";
    case VarSection::InOut: return "VAR_IN_OUT";
    case VarSection::Global: return "VAR_GLOBAL";
    case VarSection::External: return "VAR_EXTERNAL";
    case VarSection::Access: return "VAR_ACCESS";
    case VarSection::Config: return "VAR_CONFIG";
  }
  return "VAR";
}

const char* binop_text(BinOp op) {
  switch (op) {
    case BinOp::Or: return "OR";
    case BinOp::Xor: return "XOR";
    case BinOp::And: return "AND";
    case BinOp::Eq: return "=";
    case BinOp::Neq: return "<>";
    case BinOp::Lt: return "<";
    case BinOp::Le: return "<=";
    case BinOp::Gt: return ">";
    case BinOp::Ge: return ">=";
    case BinOp::Add: return "+";
    case BinOp::Sub: return "-";
    case BinOp::Mul: return "*";
    case BinOp::Div: return "/";
    case BinOp::Mod: return "MOD";
    case BinOp::Pow: return "**";
  }
  return "?";
}

}  // namespace stc
