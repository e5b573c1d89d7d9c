#include "compiler/automata/tgba.h"

#include <algorithm>
#include <cassert>
#include <memory_resource>

#include "compiler/common/scratch.h"

namespace vrpc::automata {

StateId Tgba::add_state() {
  out.emplace_back();
  return static_cast<StateId>(out.size() - 1);
}

void Tgba::add_edge(StateId src, StateId dst, const bdd& guard, Marks acc) {
  if (guard == bddfalse) return;
  for (TgbaEdge& e : out.at(src))
    if (e.dst == dst && e.acc == acc) {
      e.guard |= guard;
      return;
    }
  out[src].emplace_back(dst, guard, acc);  // in place: bdd has no move, a temporary costs two reference updates
}

Tgba tgba_of_nba(const Nba& a) {
  Tgba t;
  t.aps = a.aps;
  t.num_sets = 1;
  t.initial = a.initial;
  t.out.resize(a.num_states());
  t.names = a.names;
  for (StateId s = 0; s < a.num_states(); ++s) {
    t.out[s].reserve(a.out[s].size());
    for (const NbaEdge& e : a.out[s])
      t.out[s].emplace_back(e.dst, e.guard, a.accepting[s] ? Marks{1} : Marks{0});
  }
  return t;
}

Nba nba_of_state_based_tgba(const Tgba& a) {
  assert(a.num_sets <= 1);
  Nba n;
  n.aps = a.aps;
  n.initial = a.initial;
  n.names = a.names;
  n.out.reserve(a.num_states());
  n.accepting.reserve(a.num_states());
  for (StateId s = 0; s < a.num_states(); ++s) {
    bool acc = a.num_sets == 0;
    for (const TgbaEdge& e : a.out[s]) acc = acc || (e.acc & 1);
    n.add_state(acc);
  }
  for (StateId s = 0; s < a.num_states(); ++s) {
    n.out[s].reserve(a.out[s].size());
    for (const TgbaEdge& e : a.out[s]) n.add_edge(s, e.dst, e.guard);
  }
  return n;
}

SccInfo compute_sccs(const Tgba& a) {
  const std::size_t n = a.num_states();
  SccInfo info;
  info.scc_of.assign(n, -1);
  struct Frame {
    StateId s;
    std::size_t next;
  };
  // Work arrays kept between calls (the reductions call this often, on
  // small automata).
  thread_local std::vector<int> index, low;
  thread_local std::vector<char> on_stack;
  thread_local std::vector<StateId> stack;
  thread_local std::vector<Frame> call;
  index.assign(n, -1);
  low.assign(n, 0);
  on_stack.assign(n, 0);
  stack.clear();
  call.clear();
  int counter = 0;
  if (n == 0) return info;
  auto push = [&](StateId s) {
    index[s] = low[s] = counter++;
    stack.push_back(s);
    on_stack[s] = true;
    call.push_back({s, 0});
  };
  push(a.initial);
  while (!call.empty()) {
    Frame& fr = call.back();
    StateId s = fr.s;
    if (fr.next < a.out[s].size()) {
      StateId d = a.out[s][fr.next++].dst;
      if (index[d] < 0)
        push(d);
      else if (on_stack[d])
        low[s] = std::min(low[s], index[d]);
      continue;
    }
    call.pop_back();
    if (!call.empty()) low[call.back().s] = std::min(low[call.back().s], low[s]);
    if (low[s] == index[s]) {
      int id = info.count++;
      StateId x;
      do {
        x = stack.back();
        stack.pop_back();
        on_stack[x] = false;
        info.scc_of[x] = id;
      } while (x != s);
    }
  }
  info.marks.assign(info.count, 0);
  info.has_cycle.assign(info.count, false);
  for (StateId s = 0; s < n; ++s) {
    if (info.scc_of[s] < 0) continue;
    for (const TgbaEdge& e : a.out[s])
      if (info.scc_of[e.dst] == info.scc_of[s]) {
        info.has_cycle[info.scc_of[s]] = true;
        info.marks[info.scc_of[s]] |= e.acc;
      }
  }
  return info;
}

namespace {

/// What scc_filter keeps: the components reaching an accepting one, and
/// which components are accepting.
struct Usefulness {
  SccInfo info;
  std::vector<bool> useful, accepting;
};

Usefulness usefulness(const Tgba& a) {
  Usefulness u{compute_sccs(a), {}, {}};
  const SccInfo& info = u.info;
  const Marks all = a.all_sets();
  // useful[c]: component c can reach an accepting component. Components are
  // numbered in reverse topological order, so successors come first.
  u.useful.assign(info.count, false);
  u.accepting.assign(info.count, false);
  // The reachable states grouped by component (a counting sort).
  Scratch scratch;
  std::pmr::vector<std::uint32_t> start(info.count + 1, 0, scratch.get());
  for (StateId s = 0; s < a.num_states(); ++s)
    if (info.scc_of[s] >= 0) ++start[info.scc_of[s] + 1];
  for (int c = 0; c < info.count; ++c) start[c + 1] += start[c];
  std::pmr::vector<StateId> members(start[info.count], scratch.get());
  {
    std::pmr::vector<std::uint32_t> fill(start.begin(), start.end() - 1, scratch.get());
    for (StateId s = 0; s < a.num_states(); ++s)
      if (info.scc_of[s] >= 0) members[fill[info.scc_of[s]]++] = s;
  }
  for (int c = 0; c < info.count; ++c) {
    u.accepting[c] = info.has_cycle[c] && (info.marks[c] & all) == all;
    bool useful = u.accepting[c];
    for (std::uint32_t k = start[c]; k < start[c + 1] && !useful; ++k)
      for (const TgbaEdge& e : a.out[members[k]])
        if (info.scc_of[e.dst] != c && u.useful[info.scc_of[e.dst]]) {
          useful = true;
          break;
        }
    u.useful[c] = useful;
  }
  return u;
}

/// Whether scc_filter would return `a` unchanged: every state reachable
/// and useful, no mark outside an accepting component's own edges, and no
/// two edges of a state with the same destination and marks.
bool filter_is_identity(const Tgba& a, const Usefulness& u) {
  const SccInfo& info = u.info;
  for (StateId s = 0; s < a.num_states(); ++s) {
    const int c = info.scc_of[s];
    if (c < 0 || !u.useful[c]) return false;
    const auto& edges = a.out[s];
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const TgbaEdge& e = edges[i];
      if (info.scc_of[e.dst] < 0 || !u.useful[info.scc_of[e.dst]]) return false;
      if (e.acc != 0 && !(u.accepting[c] && info.scc_of[e.dst] == c)) return false;
      if (e.guard == bddfalse) return false;
      for (std::size_t j = 0; j < i; ++j)
        if (edges[j].dst == e.dst && edges[j].acc == e.acc) return false;
    }
  }
  return true;
}

Tgba filter(const Tgba& a, const Usefulness& u) {
  const SccInfo& info = u.info;
  Tgba r;
  r.aps = a.aps;
  r.num_sets = a.num_sets;
  r.out.reserve(a.num_states());
  Scratch scratch;
  std::pmr::vector<StateId> map(a.num_states(), UINT32_MAX, scratch.get());
  // Keep the original order of the kept states (deterministic output).
  for (StateId s = 0; s < a.num_states(); ++s)
    if (info.scc_of[s] >= 0 && u.useful[info.scc_of[s]]) {
      map[s] = r.add_state();
      if (!a.names.empty()) r.names.push_back(a.names[s]);
    }
  if (map[a.initial] == UINT32_MAX) {
    r.out.clear();
    r.names.clear();
    r.initial = r.add_state();
    if (!a.names.empty()) r.names.push_back("0");
    return r;
  }
  r.initial = map[a.initial];
  for (StateId s = 0; s < a.num_states(); ++s) {
    if (map[s] == UINT32_MAX) continue;
    int c = info.scc_of[s];
    r.out[map[s]].reserve(a.out[s].size());
    for (const TgbaEdge& e : a.out[s]) {
      if (map[e.dst] == UINT32_MAX) continue;
      Marks m = (u.accepting[c] && info.scc_of[e.dst] == c) ? e.acc : 0;
      r.add_edge(map[s], map[e.dst], e.guard, m);
    }
  }
  return r;
}

}  // namespace

Tgba scc_filter(const Tgba& a) { return filter(a, usefulness(a)); }

Tgba scc_filter(Tgba&& a) {
  Usefulness u = usefulness(a);
  if (filter_is_identity(a, u)) return std::move(a);
  return filter(a, u);
}

}  // namespace vrpc::automata
