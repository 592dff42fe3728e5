// PLCopen TC6 XML 2.01 export of a checked project.
//
// Mapping (ST as written → XML; expressions are printed with the AST printer, so bounds, lengths,
// enumeration values and initial values keep their spelling, e.g. `ARRAY[1..N]`, `E_Mode#Auto`):
//   TYPE entries            → types/dataTypes/dataType (baseType + initialValue)
//   FUNCTION / FB / PROGRAM → types/pous/pou (interface with one var list per VAR block, body/ST)
//   CONFIGURATION           → instances/configurations/configuration: resources (tasks with their
//                             program instances, resource globals, task-less program instances),
//                             configuration globals
//   top-level VAR_GLOBAL    → the project's addData, as CODESYS stores global variable lists
//                             (data name "http://www.3s-software.com/plcopenxml/globalvars"), one
//                             globalVars per block, named after the source file
// What TC6 has no place for goes to addData in the namespace urn:deltaplc:stc (resource `ON`, an
// implicit single resource, `PROGRAM RETAIN`, program parameter connections).
// Comments next to declarations become <documentation>. The standard FBs of the prelude and TEST
// blocks are not exported.
#include "plcopen/xml_export.hpp"

#include <cctype>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>

#include "plcopen/st_comments.hpp"
#include "plcopen/xml_writer.hpp"
#include "stage2_parser/printer.hpp"

#ifndef STC_VERSION
#define STC_VERSION "0.1.0"
#endif

namespace stc {

namespace {

using xml::Attrs;

constexpr const char* kNsTc6 = "http://www.plcopen.org/xml/tc6_0201";
constexpr const char* kNsXhtml = "http://www.w3.org/1999/xhtml";
constexpr const char* kNsDeltaplc = "urn:deltaplc:stc";
constexpr const char* kGlobalVarsData = "http://www.3s-software.com/plcopenxml/globalvars";

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// The statements of a POU body as ST text, in the printer's canonical layout at column 0. The printer
// only prints whole units, so print a body-only POU and keep the lines between its header and END_….
std::string body_text(const Pou* p) {
  Pou tmp;
  tmp.kind = p->kind;
  tmp.name = "body";
  tmp.body = p->body;
  CompilationUnit cu;
  cu.items.push_back({CompilationUnit::ItemKind::Pou, &tmp});
  std::string printed = print_unit(cu);
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < printed.size()) {
    std::size_t nl = printed.find('\n', start);
    if (nl == std::string::npos) nl = printed.size();
    lines.push_back(printed.substr(start, nl - start));
    start = nl + 1;
  }
  // lines: "PROGRAM body", body lines (indented one level), "END_PROGRAM", ""
  std::size_t end = lines.size();
  while (end > 0 && lines[end - 1].rfind("END_", 0) != 0) --end;
  std::string out;
  for (std::size_t i = 1; i + 1 < end; ++i) {
    const std::string& l = lines[i];
    std::size_t cut = 0;
    while (cut < 4 && cut < l.size() && l[cut] == ' ') ++cut;
    out += l.substr(cut);
    out += '\n';
  }
  return out;
}

std::string file_stem(const std::string& path) {
  std::size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  std::size_t dot = base.find_last_of('.');
  if (dot != std::string::npos && dot > 0) base = base.substr(0, dot);
  std::string id;
  for (char c : base) id += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  if (id.empty() || std::isdigit(static_cast<unsigned char>(id[0]))) id = "GVL_" + id;
  return id;
}

// xsd:dateTime of SOURCE_DATE_EPOCH (reproducible builds) or of now, in UTC.
std::string creation_time() {
  std::time_t t = std::time(nullptr);
  if (const char* e = std::getenv("SOURCE_DATE_EPOCH")) {
    char* endp = nullptr;
    long long v = std::strtoll(e, &endp, 10);
    if (endp && *endp == '\0' && endp != e) t = static_cast<std::time_t>(v);
  }
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

class Exporter {
 public:
  Exporter(const Ast& ast, const Project& project, const SourceManager& sm) : ast_(ast), proj_(project), sm_(sm) {
    for (const CompilationUnit* cu : ast_.units) {
      bool prelude = !cu->items.empty();
      for (const auto& item : cu->items)
        if (item.kind != CompilationUnit::ItemKind::Pou || !static_cast<const Pou*>(item.ptr)->builtin)
          prelude = false;
      if (!prelude) units_.push_back(cu);
      for (const TypeDecl* t : cu->types) canonical_[upper(t->name)] = t->name;
      for (const Pou* p : cu->pous) canonical_[upper(p->name)] = p->name;
    }
    for (const ConfigModel& c : proj_.configs) {
      for (const TaskInfoModel& t : c.tasks) task_model_[t.decl] = &t;
      for (const ProgramInstanceModel& p : c.programs) program_model_[p.decl] = &p;
    }
  }

  std::string run() {
    w_.open("project", {{"xmlns", kNsTc6}, {"xmlns:xhtml", kNsXhtml}});
    headers();
    w_.open("types");
    w_.open("dataTypes");
    for (const CompilationUnit* cu : units_)
      for (const TypeDecl* t : cu->types) data_type_decl(t);
    w_.close();
    w_.open("pous");
    for (const CompilationUnit* cu : units_)
      for (const Pou* p : cu->pous)
        if (!p->builtin) pou(p);
    w_.close();
    w_.close();  // types
    w_.open("instances");
    w_.open("configurations");
    for (const CompilationUnit* cu : units_)
      for (const Configuration* c : cu->configs) configuration(c);
    w_.close();
    w_.close();  // instances
    global_variable_lists();
    w_.close();  // project
    return w_.str();
  }

 private:
  const Ast& ast_;
  const Project& proj_;
  const SourceManager& sm_;
  xml::Writer w_;
  std::vector<const CompilationUnit*> units_;   // the user's files (not the prelude)
  std::map<std::string, std::string> canonical_;  // upper-case → declared spelling of types and POUs
  std::map<const TaskDecl*, const TaskInfoModel*> task_model_;
  std::map<const ProgramConfig*, const ProgramInstanceModel*> program_model_;
  std::map<uint32_t, std::unique_ptr<plcopen::CommentIndex>> comments_;

  std::string canonical(const std::string& name) const {
    auto it = canonical_.find(upper(name));
    return it == canonical_.end() ? name : it->second;
  }

  // ------------------------------------------------------------ headers
  void headers() {
    w_.empty("fileHeader", {{"companyName", "deltaplc"},
                            {"productName", "stc"},
                            {"productVersion", STC_VERSION},
                            {"creationDateTime", creation_time()},
                            {"contentDescription", "IEC 61131-3 Structured Text exported by stc --plcopen-xml"}});
    std::string name, files;
    for (const CompilationUnit* cu : units_) {
      if (name.empty() && !cu->configs.empty()) name = cu->configs.front()->name;
      files += (files.empty() ? "" : ", ") + sm_.file(cu->file).path;
    }
    if (name.empty()) name = units_.empty() ? "project" : file_stem(sm_.file(units_.front()->file).path);
    w_.open("contentHeader", {{"name", name}});
    w_.text_element("Comment", "Sources: " + files);
    w_.open("coordinateInfo");
    for (const char* lang : {"fbd", "ld", "sfc"}) {
      w_.open(lang);
      w_.empty("scaling", {{"x", "1"}, {"y", "1"}});
      w_.close();
    }
    w_.close();
    w_.close();
  }

  // ------------------------------------------------------------ documentation
  const plcopen::CommentIndex& comment_index(uint32_t file) {
    auto& slot = comments_[file];
    if (!slot) slot = std::make_unique<plcopen::CommentIndex>(sm_.file(file));
    return *slot;
  }

  // Leading comment block and trailing same-line comments of a declaration.
  std::string doc_of(const Loc& loc) {
    if (loc.line == 0 || loc.file >= sm_.size()) return "";
    const plcopen::CommentIndex& ix = comment_index(loc.file);
    std::string lead = ix.leading(loc), trail = ix.trailing(loc);
    if (lead.empty()) return trail;
    if (trail.empty()) return lead;
    return lead + "\n" + trail;
  }

  void documentation(const std::string& doc) {
    if (doc.empty()) return;
    w_.open("documentation");
    w_.text_element("xhtml:p", doc);
    w_.close();
  }

  // ------------------------------------------------------------ types and values
  // The content of a ppx:dataType element (<type>, <baseType>, <returnType>).
  void data_type(const TypeSpec* ts) {
    if (!ts) {
      w_.empty("ANY");
      return;
    }
    switch (ts->kind) {
      case TypeSpecKind::Named: {
        std::string up = upper(ts->name);
        if (up == "STRING" || up == "WSTRING") w_.empty(up == "STRING" ? "string" : "wstring");
        else if (proj_.types.elementary(up)) w_.empty(proj_.types.elementary(up)->name);  // TC6 names TOD, DT
        else w_.empty("derived", {{"name", canonical(ts->name)}});
        return;
      }
      case TypeSpecKind::String: {
        Attrs a;
        if (ts->length) a.push_back({"length", print_expr(ts->length)});
        w_.empty(ts->wide ? "wstring" : "string", a);
        return;
      }
      case TypeSpecKind::Array:
        w_.open("array");
        for (const ArrayDim& d : ts->dims) w_.empty("dimension", {{"lower", print_expr(d.lo)}, {"upper", print_expr(d.hi)}});
        w_.open("baseType");
        data_type(ts->elem);
        w_.close();
        w_.close();
        return;
      case TypeSpecKind::Subrange: {
        const Type* base = proj_.types.elementary(upper(ts->name));
        const char* tag = base && !base->is_signed ? "subrangeUnsigned" : "subrangeSigned";
        w_.open(tag);
        w_.empty("range", {{"lower", print_expr(ts->lo)}, {"upper", print_expr(ts->hi)}});
        w_.open("baseType");
        TypeSpec named;
        named.name = ts->name;
        data_type(&named);
        w_.close();
        w_.close();
        return;
      }
      case TypeSpecKind::Enum:
        w_.open("enum");
        w_.open("values");
        for (const EnumValue& v : ts->values) {
          Attrs a = {{"name", v.name}};
          if (v.value) a.push_back({"value", print_expr(v.value)});
          w_.empty("value", a);
        }
        w_.close();
        if (!ts->name.empty()) {
          w_.open("baseType");
          TypeSpec named;
          named.name = ts->name;
          data_type(&named);
          w_.close();
        }
        w_.close();
        return;
      case TypeSpecKind::Struct:
        w_.open("struct");
        for (const VarDecl* m : ts->members) variable(m);
        w_.close();
        return;
    }
  }

  // The content of a ppx:value element.
  void value(const Initializer* in) {
    if (!in) {
      w_.empty("simpleValue");  // no value attribute: the element type's default
      return;
    }
    switch (in->kind) {
      case InitKind::Expr: w_.empty("simpleValue", {{"value", print_expr(in->expr)}}); return;
      case InitKind::Array:
        w_.open("arrayValue");
        for (const ArrayInitItem& it : in->items) {
          Attrs a;
          if (it.repeat) a.push_back({"repetitionValue", print_expr(it.repeat)});
          w_.open("value", a);
          value(it.value);
          w_.close();
        }
        w_.close();
        return;
      case InitKind::Struct:
        w_.open("structValue");
        for (const StructInitItem& f : in->fields) {
          w_.open("value", {{"member", f.name}});
          value(f.value);
          w_.close();
        }
        w_.close();
        return;
    }
  }

  void data_type_decl(const TypeDecl* t) {
    w_.open("dataType", {{"name", t->name}});
    w_.open("baseType");
    data_type(t->spec);
    w_.close();
    if (t->init) {
      w_.open("initialValue");
      value(t->init);
      w_.close();
    }
    documentation(doc_of(t->loc));
    w_.close();
  }

  // ------------------------------------------------------------ variables
  void variable(const VarDecl* v) {
    Attrs a = {{"name", v->name}};
    if (!v->located.empty()) a.push_back({"address", "%" + v->located});
    w_.open("variable", a);
    w_.open("type");
    data_type(v->type);
    w_.close();
    if (v->init) {
      w_.open("initialValue");
      value(v->init);
      w_.close();
    }
    documentation(doc_of(v->loc));
    w_.close();
  }

  static Attrs var_list_attrs(const VarBlock* b) {
    Attrs a;
    if (b->constant) a.push_back({"constant", "true"});
    if (b->retain) a.push_back({"retain", "true"});
    if (b->non_retain) a.push_back({"nonretain", "true"});
    return a;
  }

  void var_list(const char* tag, const VarBlock* b, Attrs a = {}) {
    for (auto& kv : var_list_attrs(b)) a.push_back(kv);
    w_.open(tag, a);
    for (const VarDecl* v : b->vars) variable(v);
    w_.close();
  }

  static const char* section_tag(VarSection s) {
    switch (s) {
      case VarSection::Var: return "localVars";
      case VarSection::Temp: return "tempVars";
      case VarSection::Input: return "inputVars";
      case VarSection::Output: return "outputVars";
      case VarSection::InOut: return "inOutVars";
      case VarSection::External: return "externalVars";
      case VarSection::Global: return "globalVars";
      case VarSection::Access: return "accessVars";
      case VarSection::Config: return nullptr;  // no place in a POU interface (and rejected by stc)
    }
    return nullptr;
  }

  // ------------------------------------------------------------ POUs
  void pou(const Pou* p) {
    const char* kind = p->kind == PouKind::Function ? "function"
                       : p->kind == PouKind::FunctionBlock ? "functionBlock"
                                                           : "program";
    w_.open("pou", {{"name", p->name}, {"pouType", kind}});
    w_.open("interface");
    if (p->kind == PouKind::Function) {
      w_.open("returnType");
      data_type(p->result);
      w_.close();
    }
    for (const VarBlock* b : p->blocks)
      if (const char* tag = section_tag(b->section)) var_list(tag, b);
    w_.close();
    w_.open("body");
    w_.open("ST");
    w_.text_element("xhtml:p", body_text(p));
    w_.close();
    w_.close();
    documentation(doc_of(p->loc));
    w_.close();
  }

  // ------------------------------------------------------------ configurations
  static bool same_name(const std::string& a, const std::string& b) { return upper(a) == upper(b); }

  void configuration(const Configuration* c) {
    w_.open("configuration", {{"name", c->name}});
    bool implicit = c->resources.size() == 1 && c->resources[0]->name.empty();
    for (const Resource* r : c->resources) resource(c, r, implicit);
    for (const VarBlock* b : c->globals) var_list("globalVars", b);
    documentation(doc_of(c->loc));
    w_.close();
  }

  void resource(const Configuration* c, const Resource* r, bool implicit) {
    w_.open("resource", {{"name", implicit ? c->name + "_Resource" : r->name}});
    // Tasks with the program instances that run in them. stc resolves WITH against every task of the
    // configuration, so an instance sits under its task even if the task is declared in another resource.
    for (const TaskDecl* t : r->tasks) {
      Attrs a = {{"name", t->name}};
      if (t->single) a.push_back({"single", print_expr(t->single)});
      if (t->interval) a.push_back({"interval", print_expr(t->interval)});
      auto tm = task_model_.find(t);
      int64_t prio = tm != task_model_.end() ? tm->second->priority : 0;
      if (prio < 0) prio = 0;  // ppx:task/@priority is 0..65535
      if (prio > 65535) prio = 65535;
      a.push_back({"priority", std::to_string(prio)});
      w_.open("task", a);
      for (const Resource* owner : c->resources)
        for (const ProgramConfig* pc : owner->programs)
          if (!pc->task.empty() && same_name(pc->task, t->name)) pou_instance(pc);
      documentation(doc_of(t->loc));
      w_.close();
    }
    for (const VarBlock* b : r->globals) var_list("globalVars", b);
    for (const ProgramConfig* pc : r->programs)
      if (pc->task.empty() || !task_exists(c, pc->task)) pou_instance(pc);
    if (!r->on.empty() || implicit) {
      w_.open("addData");
      w_.open("data", {{"name", std::string(kNsDeltaplc) + ":resource"}, {"handleUnknown", "preserve"}});
      Attrs a = {{"xmlns:dp", kNsDeltaplc}};
      if (!r->on.empty()) a.push_back({"on", r->on});
      if (implicit) a.push_back({"implicit", "true"});
      w_.empty("dp:resource", a);
      w_.close();
      w_.close();
    }
    if (!implicit) documentation(doc_of(r->loc));
    w_.close();
  }

  static bool task_exists(const Configuration* c, const std::string& name) {
    for (const Resource* r : c->resources)
      for (const TaskDecl* t : r->tasks)
        if (same_name(t->name, name)) return true;
    return false;
  }

  void pou_instance(const ProgramConfig* pc) {
    std::vector<Attrs> connections;
    auto pm = program_model_.find(pc);
    if (pm != program_model_.end() && !pm->second->connections.empty()) {
      for (const auto& [param, arg] : pm->second->connections) {
        Attrs a = {{"parameter", param ? param->name : arg->name}, {"direction", arg->is_output ? "output" : "input"}};
        if (arg->negated) a.push_back({"negated", "true"});
        a.push_back({"expression", print_expr(arg->value)});
        connections.push_back(a);
      }
    } else {
      for (const Arg& arg : pc->args) {
        Attrs a = {{"parameter", arg.name}, {"direction", arg.is_output ? "output" : "input"}};
        if (arg.negated) a.push_back({"negated", "true"});
        a.push_back({"expression", print_expr(arg.value)});
        connections.push_back(a);
      }
    }
    Attrs inst = {{"name", pc->name}, {"typeName", canonical(pc->type)}};
    std::string doc = doc_of(pc->loc);
    if (!pc->retain && connections.empty() && doc.empty()) {
      w_.empty("pouInstance", inst);
      return;
    }
    w_.open("pouInstance", inst);
    if (!pc->retain && connections.empty()) {
      documentation(doc);
      w_.close();
      return;
    }
    w_.open("addData");
    w_.open("data", {{"name", std::string(kNsDeltaplc) + ":program"}, {"handleUnknown", "preserve"}});
    Attrs a = {{"xmlns:dp", kNsDeltaplc}};
    if (pc->retain) a.push_back({"retain", "true"});
    if (connections.empty()) {
      w_.empty("dp:program", a);
    } else {
      w_.open("dp:program", a);
      for (const Attrs& c : connections) w_.empty("dp:connection", c);
      w_.close();
    }
    w_.close();
    w_.close();
    documentation(doc);
    w_.close();
  }

  // ------------------------------------------------------------ global variable lists
  void global_variable_lists() {
    bool any = false;
    for (const CompilationUnit* cu : units_) any = any || !cu->globals.empty();
    if (!any) return;
    w_.open("addData");
    std::map<std::string, int> used;
    for (const CompilationUnit* cu : units_) {
      for (const VarBlock* b : cu->globals) {
        std::string name = file_stem(sm_.file(cu->file).path);
        int n = ++used[upper(name)];
        if (n > 1) name += "_" + std::to_string(n);
        w_.open("data", {{"name", kGlobalVarsData}, {"handleUnknown", "implementation"}});
        var_list("globalVars", b, {{"name", name}});
        w_.close();
      }
    }
    w_.close();
  }
};

}  // namespace

std::string export_plcopen_xml(const Ast& ast, const Project& project, const SourceManager& sm) {
  return Exporter(ast, project, sm).run();
}

}  // namespace stc
