// Stage 3, configurations: CONFIGURATION, RESOURCE, TASK and program instances (the task table).
#include "stage3_sema/checker.hpp"

#include <set>

namespace stc::sema_detail {

void Sema::check_config(Configuration* c) {
  ConfigModel m;
  m.decl = c;
  scope_ = &global_scope_;
  std::set<std::string> task_names, inst_names;
  for (Resource* r : c->resources) {
    for (TaskDecl* t : r->tasks) {
      TaskInfoModel tm;
      tm.decl = t;
      tm.name = t->name;
      if (!task_names.insert(upper(t->name)).second) error(t->loc, "duplicate declaration of " + q(t->name));
      if (t->interval) {
        const Type* it = check_expr(t->interval, T.time());
        if (it->kind != TypeKind::Time || t->interval->kind != ExprKind::TimeLit) {
          if (it->kind != TypeKind::Error) error(t->interval->loc, "INTERVAL must be a TIME literal");
        } else {
          tm.interval_ns = static_cast<int64_t>(static_cast<__int128>(t->interval->ival));
          if (tm.interval_ns <= 0) error(t->interval->loc, "INTERVAL must be positive");
        }
      }
      if (t->priority) {
        auto p = const_int(t->priority);
        if (!p) error(t->priority->loc, "PRIORITY must be a constant integer");
        else if (*p < 0 || *p > 2147483647) error(t->priority->loc, "PRIORITY must be between 0 and 2147483647");
        else tm.priority = static_cast<int64_t>(*p);
        check_expr(t->priority, T.dint());
        settle(t->priority);
      } else {
        error(t->loc, "TASK " + q(t->name) + " needs a PRIORITY");
      }
      if (t->single) {
        const Type* st = check_expr(t->single, T.boolean());
        if (st->kind != TypeKind::Bool && st->kind != TypeKind::Error) error(t->single->loc, "SINGLE must be a BOOL variable");
        if (t->single->kind == ExprKind::Name) tm.single = t->single->sym;
      }
      if (!t->interval && !t->single) error(t->loc, "TASK " + q(t->name) + " needs an INTERVAL or a SINGLE trigger");
      m.tasks.push_back(tm);
    }
  }
  for (Resource* r : c->resources) {
    for (ProgramConfig* pc : r->programs) {
      ProgramInstanceModel pm;
      pm.decl = pc;
      pm.cpp = proj_.names.outer(pc->name);
      if (!inst_names.insert(upper(pc->name)).second) error(pc->loc, "duplicate declaration of " + q(pc->name));
      auto it = type_syms_.find(upper(pc->type));
      if (it == type_syms_.end() || it->second->kind != SymKind::Pou || it->second->pou->kind != PouKind::Program) {
        error(pc->type_loc, "unknown program type " + q(pc->type));
      } else {
        pm.type = it->second->pou;
      }
      if (!pc->task.empty()) {
        for (std::size_t i = 0; i < m.tasks.size(); ++i)
          if (upper(m.tasks[i].name) == upper(pc->task)) pm.task = static_cast<int>(i);
        if (pm.task < 0) error(pc->task_loc, "unknown task " + q(pc->task));
      }
      if (pm.type && !pc->args.empty()) {
        Expr fake;
        fake.kind = ExprKind::Call;
        fake.loc = pc->type_loc;
        Expr callee;
        callee.kind = ExprKind::Name;
        callee.text = pc->name;
        callee.loc = pc->loc;
        fake.lhs = &callee;
        fake.args = pc->args;
        in_test_ = true;  // connections may read/write globals directly
        bind_args(&fake, pm.type, pc->name, true);
        in_test_ = false;
        pc->args = fake.args;
        auto params = params_of(pm.type);
        for (std::size_t i = 0; i < fake.bound.size(); ++i) {
          if (!fake.bound[i]) continue;
          std::size_t idx = static_cast<std::size_t>(fake.bound[i] - fake.args.data());
          pm.connections.push_back({params[i], &pc->args[idx]});
        }
      }
      m.programs.push_back(pm);
    }
  }
  scope_ = nullptr;
  proj_.configs.push_back(m);
}

}  // namespace stc::sema_detail
