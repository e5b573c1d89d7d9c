#include "compiler/spec/lower.h"

#include <filesystem>
#include <unordered_map>

#include "compiler/spec/parser.h"

namespace vrpc::spec {

namespace {

using ast::Expr;
using ast::ExprKind;
using ltl::Formula;
using ltl::Op;

/// A lowered formula and its nesting depth (for the expansion limit).
struct Lowered {
  Formula f;      ///< null after an error
  int depth = 0;  ///< tree height after expansion
};

Op op_of(ExprKind k) {
  switch (k) {
    case ExprKind::kNot:
      return Op::kNot;
    case ExprKind::kX:
      return Op::kX;
    case ExprKind::kF:
      return Op::kF;
    case ExprKind::kG:
      return Op::kG;
    case ExprKind::kAnd:
      return Op::kAnd;
    case ExprKind::kOr:
      return Op::kOr;
    case ExprKind::kXor:
      return Op::kXor;
    case ExprKind::kImplies:
      return Op::kImplies;
    case ExprKind::kEquiv:
      return Op::kEquiv;
    case ExprKind::kU:
      return Op::kU;
    case ExprKind::kR:
      return Op::kR;
    case ExprKind::kW:
      return Op::kW;
    default:
      return Op::kM;
  }
}

bool is_temporal(ExprKind k) {
  return k == ExprKind::kX || k == ExprKind::kF || k == ExprKind::kG || k == ExprKind::kU ||
         k == ExprKind::kR || k == ExprKind::kW || k == ExprKind::kM;
}

bool has_object(Formula f) {
  for (Formula p : ltl::atomic_propositions(f))
    if (p.prop().is_bound_object()) return true;
  return false;
}

class Lowerer {
 public:
  Lowerer(const std::shared_ptr<const SourceFile>& src, Diagnostics& diags)
      : src_(src), diags_(diags) {}

  /// Definitions visible to `$name`; null for a bare formula.
  struct Env {
    std::vector<Definition>* defs;                        ///< every definition of the file
    std::unordered_map<std::string, std::size_t>* index;  ///< name -> position in defs
    std::vector<Lowered>* lowered;                        ///< defs' lowered forms (null: failed)
    std::vector<bool>* done;                              ///< lowered already
    std::ptrdiff_t current = -1;  ///< definition being lowered, or -1 (task)
  };

  Lowered lower(const Expr& e, const Env* env) { return walk(e, env, nullptr); }

 private:
  std::string text(Span s) const { return src_->text().substr(s.begin, s.end - s.begin); }

  Diagnostic& error(Span s, std::string msg) { return diags_.error(src_, s, std::move(msg)); }

  /// `binding_of` is the object class while inside a binding.
  Lowered walk(const Expr& e, const Env* env, const std::string* binding_of) {
    switch (e.kind) {
      case ExprKind::kTrue:
        return {Formula::tt(), 1};
      case ExprKind::kFalse:
        return {Formula::ff(), 1};
      case ExprKind::kName:
        return {Formula::ap(e.name), 1};
      case ExprKind::kObject: {
        if (binding_of) {
          error(e.span, "object '" + text(e.span) + "' inside the binding of '" + *binding_of +
                            "'; a binding names only regions");
          return {};
        }
        Lowered b = walk(*e.kids[0], env, &e.name);
        if (!b.f) return {};
        return {Formula::object(e.name, b.f), b.depth + 1};
      }
      case ExprKind::kRef:
        return ref(e, env, binding_of);
      default:
        break;
    }
    if (binding_of && is_temporal(e.kind)) {
      error(e.op_span, "temporal operator '" + text(e.op_span) + "' inside the binding of '" +
                           *binding_of + "'; a binding is a Boolean formula over regions");
      return {};
    }
    std::vector<Formula> kids;
    int depth = 0;
    bool ok = true;
    for (const ast::ExprPtr& k : e.kids) {
      Lowered l = walk(*k, env, binding_of);
      if (!l.f) ok = false;
      kids.push_back(l.f);
      depth = std::max(depth, l.depth);
    }
    if (!ok) return {};
    return {Formula::make(op_of(e.kind), std::move(kids)), depth + 1};
  }

  Lowered ref(const Expr& e, const Env* env, const std::string* binding_of) {
    if (!env) {
      error(e.span,
            "'" + text(e.span) + "' refers to a definition, but a bare formula has no definitions");
      return {};
    }
    auto it = env->index->find(e.name);
    if (it == env->index->end()) {
      Diagnostic& d = error(e.span, "unknown definition '$" + e.name + "'");
      std::vector<std::string> names;
      for (const Definition& def : *env->defs) names.push_back(def.name);
      std::string best = closest_match(e.name, names);
      if (!best.empty()) {
        const Definition& def = (*env->defs)[env->index->at(best)];
        d.notes.push_back(
            {Severity::kNote, "did you mean '$" + best + "'?", src_, def.name_span, {}, {}});
      }
      return {};
    }
    std::size_t i = it->second;
    Definition& def = (*env->defs)[i];
    ++def.uses;
    if (env->current >= 0 && static_cast<std::ptrdiff_t>(i) == env->current) {
      error(e.span,
            "definition '" + e.name + "' refers to itself (definitions cannot be recursive)");
      return {};
    }
    if (!(*env->done)[i]) {
      Diagnostic& d = error(e.span, "'$" + e.name + "' is used before its definition");
      d.notes.push_back(
          {Severity::kNote, "'" + e.name + "' is defined here", src_, def.name_span, {}, {}});
      return {};
    }
    Lowered l = (*env->lowered)[i];
    if (!l.f) return {};  // the definition itself had an error
    if (binding_of && (!l.f.is_boolean() || has_object(l.f))) {
      error(e.span, "'$" + e.name + "' is not a Boolean formula over regions, so it cannot be " +
                        "the binding of '" + *binding_of + "'");
      return {};
    }
    if (l.depth > kMaxNesting) {
      error(e.span, "formula nested too deeply after expanding '$" + e.name + "' (more than " +
                        std::to_string(kMaxNesting) + " levels)");
      return {};
    }
    return l;
  }

  std::shared_ptr<const SourceFile> src_;
  Diagnostics& diags_;
};

void collect_conjuncts(const Expr& e, std::vector<const Expr*>& out) {
  if (e.kind == ExprKind::kAnd) {
    for (const ast::ExprPtr& k : e.kids) collect_conjuncts(*k, out);
  } else {
    out.push_back(&e);
  }
}

Diagnostic note(const std::shared_ptr<const SourceFile>& src, Span s, std::string msg) {
  return {Severity::kNote, std::move(msg), src, s, {}, {}};
}

}  // namespace

ltl::Formula lower_formula(const ast::Expr& e, const std::shared_ptr<const SourceFile>& src,
                           Diagnostics& diags) {
  Lowerer lw(src, diags);
  return lw.lower(e, nullptr).f;
}

std::optional<Mission> lower_mission(std::shared_ptr<const ast::File> file,
                                     const std::shared_ptr<const SourceFile>& src,
                                     Diagnostics& diags) {
  std::size_t errors_before = diags.error_count();
  Mission m;
  m.source = src;
  m.syntax = file;
  m.name = std::filesystem::path(src->path()).stem().string();

  const ast::Item* mission_item = nullptr;
  const ast::Item* map_item = nullptr;
  const ast::Item* task_item = nullptr;
  std::unordered_map<std::string, std::size_t> index;
  std::vector<const ast::Item*> let_items;
  for (const ast::Item& it : file->items) {
    switch (it.kind) {
      case ast::ItemKind::kMission:
        if (mission_item) {
          diags
              .error(src, it.keyword_span,
                     "duplicate 'mission'; a mission file names its mission once")
              .notes.push_back(note(src, mission_item->keyword_span, "first 'mission' is here"));
        } else {
          mission_item = &it;
          m.name = it.name;
        }
        break;
      case ast::ItemKind::kMap:
        if (map_item) {
          diags.error(src, it.keyword_span, "duplicate 'map'; a mission refers to one map")
              .notes.push_back(note(src, map_item->keyword_span, "first 'map' is here"));
        } else {
          map_item = &it;
          m.map = it.name;
          m.map_span = it.name_span;
        }
        break;
      case ast::ItemKind::kLet: {
        auto [pos, fresh] = index.emplace(it.name, m.definitions.size());
        if (!fresh) {
          diags.error(src, it.name_span, "'" + it.name + "' is already defined")
              .notes.push_back(note(src, m.definitions[pos->second].name_span,
                                    "previous definition of '" + it.name + "' is here"));
          break;
        }
        m.definitions.push_back({it.name, it.name_span, it.span, {}, 0});
        let_items.push_back(&it);
        break;
      }
      case ast::ItemKind::kTask:
        if (task_item) {
          diags.error(src, it.keyword_span, "duplicate 'task'; a mission has exactly one task")
              .notes.push_back(note(src, task_item->keyword_span, "first 'task' is here"));
        } else {
          task_item = &it;
        }
        break;
    }
  }

  Lowerer lw(src, diags);
  std::vector<Lowered> lowered(m.definitions.size());
  std::vector<bool> done(m.definitions.size(), false);
  Lowerer::Env env{&m.definitions, &index, &lowered, &done, -1};
  for (std::size_t i = 0; i < let_items.size(); ++i) {
    env.current = static_cast<std::ptrdiff_t>(i);
    if (let_items[i]->formula) lowered[i] = lw.lower(*let_items[i]->formula, &env);
    m.definitions[i].formula = lowered[i].f;
    done[i] = true;
  }
  env.current = -1;

  bool task_ok = false;
  if (!task_item) {
    std::uint32_t end = static_cast<std::uint32_t>(src->text().size());
    diags.error(src, {end, end}, "the mission has no task; add a line 'task <formula>'");
  } else if (task_item->formula) {
    std::vector<const Expr*> parts;
    collect_conjuncts(*task_item->formula, parts);
    std::vector<ltl::Formula> fs;
    task_ok = true;
    for (const Expr* p : parts) {
      Lowered l = lw.lower(*p, &env);
      if (!l.f) {
        task_ok = false;
        continue;
      }
      m.conjuncts.push_back({l.f, p->span});
      fs.push_back(l.f);
    }
    if (task_ok) {
      m.task = fs.size() == 1 ? fs[0] : Formula::And(fs);
      m.task_span = task_item->formula->span;
    }
  }
  if (task_ok) {
    for (const Definition& d : m.definitions)
      if (d.uses == 0)
        diags.warning(src, d.name_span, "unused-definition",
                      "definition '" + d.name + "' is never used");
  }
  if (diags.error_count() > errors_before) return std::nullopt;
  return m;
}

}  // namespace vrpc::spec
