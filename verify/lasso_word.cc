#include "verify/lasso_word.h"

namespace vrpc::verify {

namespace {

void append(const world::TaskLabeling& lab, world::Point a, world::Point b, bool suffix,
            std::size_t seg, std::vector<automata::Letter>& out, std::vector<LetterSite>& sites) {
  const world::Label la = lab.label_at(a), lb = lab.label_at(b);
  if (!(a == b)) {
    std::vector<world::LabelChange> ch = lab.label_changes(a, b);
    for (std::size_t j = 0; j < ch.size(); ++j) {
      if (j == 0 && ch[j].label == la) continue;
      if (j + 1 == ch.size() && ch[j].label == lb) continue;
      out.push_back(ch[j].label);
      sites.push_back({suffix, seg, world::lerp(a, b, ch[j].t)});
    }
  }
  out.push_back(lb);
  sites.push_back({suffix, seg, b});
}

world::Point pt(const bundle::Step& s) { return {s.at.x, s.at.y}; }

}  // namespace

SitedWord lasso_word(const bundle::Lasso& lasso, const world::TaskLabeling& lab) {
  SitedWord w;
  w.word.aps = lab.props();
  if (lasso.prefix.empty() || lasso.suffix.empty()) return w;
  w.word.prefix.push_back(lab.label_at(pt(lasso.prefix[0])));
  w.sites.push_back({false, 0, pt(lasso.prefix[0])});
  for (std::size_t i = 0; i + 1 < lasso.prefix.size(); ++i)
    append(lab, pt(lasso.prefix[i]), pt(lasso.prefix[i + 1]), false, i, w.word.prefix, w.sites);
  const std::size_t n = lasso.suffix.size();
  for (std::size_t i = 0; i < n; ++i)
    append(lab, pt(lasso.suffix[i]), pt(lasso.suffix[(i + 1) % n]), true, i, w.word.cycle, w.sites);
  return w;
}

}  // namespace vrpc::verify
