#include "runtime/executive/mission_model.h"

#include "compiler/automata/hoa.h"
#include "compiler/common/sha256.h"
#include "compiler/spec/parse.h"
#include "compiler/world/map_loader.h"

namespace vrpc::executive {

const automata::CubeGuard* MissionModel::guard(State q, State r) const {
  for (const Edge& e : out_[q])
    if (e.dst == r) return &e.guard;
  return nullptr;
}

bool MissionModel::accepting_sink(State q) const {
  const automata::CubeGuard* g = guard(q, q);
  return accepting(q) && g && g->is_true();
}

bool MissionModel::takes(State q, State r, Letter l) const {
  const automata::CubeGuard* g = guard(q, r);
  return g && g->holds(l);
}

std::string MissionModel::letter_to_string(Letter l) const {
  std::string s = "{";
  for (std::size_t i = 0; i < props_.size(); ++i)
    if (l >> i & 1) {
      if (s.size() > 1) s += ", ";
      s += props_[i].name;
    }
  return s + "}";
}

MissionModel MissionModel::with_own_world() const {
  MissionModel m = *this;
  m.world_ = std::make_shared<const world::World>(world_->map());
  // Bindings are interned formulas (immutable, shared): nothing else to copy.
  return m;
}

int MissionModel::prop_index(const std::string& name) const {
  for (std::size_t i = 0; i < props_.size(); ++i)
    if (props_[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

/// Adds an error without location.
void add_error(Diagnostics& diags, std::string msg) {
  diags.error(nullptr, Span{}, std::move(msg));
}

}  // namespace

std::optional<MissionModel> MissionModel::load(const std::string& bundle_path,
                                               const std::string& map_path, Diagnostics& diags) {
  std::shared_ptr<const SourceFile> src;
  try {
    src = SourceFile::read(bundle_path);
  } catch (const std::exception& e) {
    add_error(diags, (e.what()));
    return std::nullopt;
  }
  bundle::BundleRead read = bundle::parse_bundle(src);
  diags.append(read.diags);
  if (!read.bundle) return std::nullopt;

  MissionModel m;
  m.bundle_ = std::move(*read.bundle);
  const bundle::Bundle& b = m.bundle_;

  // The map: the one given, which must be the file the bundle was planned on.
  std::string path = map_path.empty() ? b.map.path : map_path;
  std::shared_ptr<const SourceFile> map_src;
  try {
    map_src = SourceFile::read(path);
  } catch (const std::exception& e) {
    add_error(diags, (std::string(e.what()) + " (the bundle's map)"));
    return std::nullopt;
  }
  if (sha256_hex(map_src->text()) != b.map.sha256) {
    add_error(diags, ("the map '" + path + "' is not the map the bundle '" + bundle_path +
                      "' was planned on ('" + b.map.path + "', sha256 " +
                      b.map.sha256.substr(0, 12) + "…); recompile the mission"));
    return std::nullopt;
  }
  world::MapLoadOptions opts;
  opts.connectivity_checks = false;
  world::MapParse mp = world::load_map(map_src, opts);
  if (mp.diags.has_errors()) diags.append(mp.diags);
  if (!mp.map) return std::nullopt;
  m.world_ = std::make_shared<const world::World>(std::move(*mp.map));

  // Propositions.
  for (const bundle::Proposition& p : b.propositions) {
    PropInfo info;
    info.name = p.name;
    info.is_region = p.kind == "region";
    if (info.is_region) {
      info.region = p.name;
    } else {
      info.object_class = p.object_class;
      if (!p.binding.empty()) {
        spec::FormulaParse fp = spec::parse_formula(p.binding);
        if (!fp.formula) {
          add_error(diags,
                    ("bundle proposition '" + p.name + "' has a bad binding '" + p.binding + "'"));
          return std::nullopt;
        }
        try {
          m.world_->check_region_formula(fp.formula);
        } catch (const std::invalid_argument& e) {
          add_error(diags, ("bundle proposition '" + p.name + "': " + e.what()));
          return std::nullopt;
        }
        info.binding = fp.formula;
      }
    }
    m.props_.push_back(std::move(info));
  }

  // The NBA, converted to cube guards once (BuDDy stays on this thread).
  auto hoa_src = std::make_shared<const SourceFile>(bundle_path + ":nba.hoa", b.nba_hoa);
  automata::HoaParse hp = automata::parse_hoa(hoa_src);
  diags.append(hp.diags);
  if (!hp.nba) return std::nullopt;
  const automata::Nba& nba = *hp.nba;
  if (nba.aps.size() != m.props_.size()) {
    add_error(diags, ("the bundle's NBA has " + std::to_string(nba.aps.size()) +
                      " propositions but its proposition list " + std::to_string(m.props_.size())));
    return std::nullopt;
  }
  for (std::size_t i = 0; i < nba.aps.size(); ++i)
    if (nba.aps[i].ap_name() != m.props_[i].name) {
      add_error(diags,
                ("the bundle's NBA proposition " + std::to_string(i) + " is '" +
                 nba.aps[i].ap_name() + "', its proposition list says '" + m.props_[i].name + "'"));
      return std::nullopt;
    }
  m.initial_ = static_cast<State>(nba.initial);
  m.out_.resize(nba.num_states());
  m.accepting_.resize(nba.num_states());
  for (std::size_t q = 0; q < nba.num_states(); ++q) {
    m.accepting_[q] = nba.accepting[q];
    for (const automata::NbaEdge& e : nba.out[q])
      m.out_[q].push_back({static_cast<State>(e.dst), automata::cube_guard(e.guard, nba.aps)});
  }
  return m;
}

}  // namespace vrpc::executive
