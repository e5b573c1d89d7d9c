#include "compiler/automata/dot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "compiler/automata/bdd_dict.h"
#include "compiler/automata/text.h"

namespace vrpc::automata {
namespace {

const ltl::Formula a = ltl::Formula::ap("a"), b = ltl::Formula::ap("b");

Nba sample() {
  ensure_bdd_init();
  Nba n;
  n.aps = {a, b};
  n.add_state(false);
  n.add_state(true);
  n.add_edge(0, 0, bdd_of_ap(a) & !bdd_of_ap(b));
  n.add_edge(0, 1, bdd_of_ap(b));
  n.add_edge(1, 1, bddtrue);
  n.names = {"a U \"b\"", ""};
  return n;
}

TEST(Dot, Structure) {
  std::string d = to_dot(sample(), "a U b");
  EXPECT_EQ(d,
            "digraph \"nba\" {\n"
            "  rankdir=LR;\n"
            "  label=\"a U b\";\n"
            "  labelloc=\"t\";\n"
            "  node [shape=circle];\n"
            "  I [label=\"\", style=invis, width=0];\n"
            "  I -> 0;\n"
            "  0 [label=\"0\", tooltip=\"a U \\\"b\\\"\"];\n"
            "  1 [label=\"1\", shape=doublecircle];\n"
            "  0 -> 0 [label=\"a & !b\"];\n"
            "  0 -> 1 [label=\"b\"];\n"
            "  1 -> 1 [label=\"1\"];\n"
            "}\n");
}

TEST(Dot, RendersWithGraphviz) {
  if (access("/usr/bin/dot", X_OK) != 0) GTEST_SKIP() << "no /usr/bin/dot";
  std::string path = std::string(VRPC_BINARY_DIR) + "/dot_test_" + std::to_string(getpid());
  {
    std::ofstream out(path + ".dot");
    out << to_dot(sample(), "a U b");
  }
  std::string cmd = "/usr/bin/dot -Tsvg " + path + ".dot -o " + path + ".svg 2>" + path + ".err";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream err(path + ".err");
  std::string e((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_EQ(e, "");
  std::ifstream svg(path + ".svg");
  std::string s((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(s.find("<svg"), std::string::npos);
  EXPECT_NE(s.find("a &amp; !b"), std::string::npos);
  std::remove((path + ".dot").c_str());
  std::remove((path + ".svg").c_str());
  std::remove((path + ".err").c_str());
}

TEST(Text, Summary) {
  EXPECT_EQ(to_text(sample()),
            "Nba: 2 states, 3 edges, 1 accepting, initial 0\n"
            "APs: a b\n"
            "State 0 \"a U \"b\"\":\n"
            "  -> 0 : a & !b\n"
            "  -> 1 : b\n"
            "State 1 (accepting):\n"
            "  -> 1 : 1\n");
  Nba empty;
  EXPECT_EQ(to_text(empty), "Nba: 0 states, 0 edges, 0 accepting\nAPs: (none)\n");
}

}  // namespace
}  // namespace vrpc::automata
